// hdrl render in a build configured without cairo or giflib.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

class RenderUnavailable : public testing::ScratchDirectoryTest {};

TEST_F(RenderUnavailable, SaysWhatToInstallAndWritesNothing) {
  const auto result =
      testing::run_hdrl("render --env CartPole-v1 --policy random --out " + out("pictures"));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("cannot draw pictures: install cairo and giflib"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "pictures"));
}

}  // namespace
}  // namespace hdrl

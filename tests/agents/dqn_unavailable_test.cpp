// A build configured with HDRL_WITH_TORCH=OFF names the option when asked for a DQN agent.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"

namespace hdrl {
namespace {

using DdqnUnavailable = testing::ScratchDirectoryTest;

TEST_F(DdqnUnavailable, TrainSaysThisBuildHasNoDqnAgents) {
  const auto result =
      testing::run_hdrl("train --algo ddqn --env CartPole-v1 --episodes 1 --out " + out());
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, ::testing::HasSubstr("this build of hdrl has no DQN agents "
                                                  "(configured with HDRL_WITH_TORCH=OFF)"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run" / "episodes.csv"));
}

}  // namespace
}  // namespace hdrl

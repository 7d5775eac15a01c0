// A build configured with HDRL_WITH_TORCH=OFF names the option when asked for a DQN agent.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "../support/command.hpp"

namespace hdrl {
namespace {

TEST(DdqnUnavailable, TrainSaysThisBuildHasNoDqnAgents) {
  const auto out = std::filesystem::temp_directory_path() / "hdrl-dqn-unavailable";
  const auto result =
      testing::run_hdrl("train --algo ddqn --env CartPole-v1 --episodes 1 --out " + out.string());
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, ::testing::HasSubstr("this build of hdrl has no DQN agents "
                                                  "(configured with HDRL_WITH_TORCH=OFF)"));
  EXPECT_FALSE(std::filesystem::exists(out / "episodes.csv"));
}

}  // namespace
}  // namespace hdrl

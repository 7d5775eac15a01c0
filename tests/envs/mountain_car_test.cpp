#include "hdrl/envs/mountain_car.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(MountainCar, HasGymnasiumsSpaces) {
  const MountainCar env;
  EXPECT_EQ(env.action_space().n, 3);
  EXPECT_EQ(env.observation_space().low, (std::vector<float>{-1.2F, -0.07F}));
  EXPECT_EQ(env.observation_space().high, (std::vector<float>{0.6F, 0.07F}));
}

TEST(MountainCar, ResetPlacesTheCarAtRestInTheValley) {
  MountainCar env;
  env.reset(5);
  EXPECT_GE(env.state()[0], -0.6);
  EXPECT_LT(env.state()[0], -0.4);
  EXPECT_EQ(env.state()[1], 0.0);
}

TEST(MountainCar, StopsDeadAgainstTheLeftWall) {
  MountainCar env;
  env.set_state(std::vector<double>{-1.19, -0.05});
  env.step(0);
  EXPECT_EQ(env.state(), (std::vector<double>{-1.2, 0.0}));
}

TEST(MountainCar, ClipsTheSpeedToPointZeroSeven) {
  MountainCar env;
  env.set_state(std::vector<double>{-0.52, 0.0695});
  env.step(2);
  EXPECT_EQ(env.state()[1], 0.07);
}

TEST(MountainCar, PaysMinusOneOnEveryStepIncludingTheGoal) {
  MountainCar env;
  env.set_state(std::vector<double>{0.49, 0.05});
  const StepResult result = env.step(2);
  EXPECT_TRUE(result.terminated);
  EXPECT_EQ(result.reward, -1.0);
}

TEST(MountainCar, InfoCallsReachingTheFlagTheGoal) {
  MountainCar env;
  env.set_state(std::vector<double>{-0.5, 0.0});
  EXPECT_EQ(env.step(1).info.goal_reached, false);
  env.set_state(std::vector<double>{0.49, 0.05});
  EXPECT_EQ(env.step(2).info.goal_reached, true);
}

TEST(MountainCar, GoalVelocityOptionRequiresThatSpeedAtTheGoal) {
  const auto env = make_env("MountainCar-v0", {{"goal_velocity", "0.06"}});
  env->reset(0);
  env->restorable()->set_state(std::vector<double>{0.49, 0.05});
  EXPECT_FALSE(env->step(2).terminated);
  EXPECT_THAT(
      [] {
        make_env("MountainCar-v0", {{"goal_velocity", "fast"}});
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("MountainCar-v0"), HasSubstr("goal_velocity=fast"))));
  EXPECT_THROW(make_env("MountainCar-v0", {{"goal_velocity", "0.1x"}}), Error);
  EXPECT_THROW(make_env("MountainCar-v0", {{"goal_velocity", "inf"}}), Error);
}

TEST(MountainCar, RejectsAnActionOutsideItsSpace) {
  MountainCar env;
  env.reset(0);
  EXPECT_THAT([&] { env.step(3); },
              ThrowsMessage<Error>("action 3 is outside MountainCar-v0's action space {0, 1, 2}"));
}

}  // namespace
}  // namespace hdrl

#include "hdrl/envs/acrobot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = std::numbers::pi;

TEST(Acrobot, HasGymnasiumsSpaces) {
  const Acrobot env;
  EXPECT_EQ(env.action_space().n, 3);
  EXPECT_EQ(
      env.observation_space().high,
      (std::vector<float>{1, 1, 1, 1, static_cast<float>(4 * kPi), static_cast<float>(9 * kPi)}));
}

TEST(Acrobot, ResetStateIsRoundedToFloat32WithinPointOne) {
  Acrobot env;
  env.reset(3);
  for (const double value : env.state()) {
    EXPECT_EQ(value, static_cast<double>(static_cast<float>(value)));
    EXPECT_LE(std::abs(value), 0.1);
  }
}

TEST(Acrobot, ObservesCosinesAndSinesOfTheAnglesAndTheVelocities) {
  Acrobot env;
  env.set_state(std::vector<double>{0.5, -1.0, 2.0, -3.0});
  EXPECT_EQ(env.current_observation(),
            (Observation{static_cast<float>(std::cos(0.5)), static_cast<float>(std::sin(0.5)),
                         static_cast<float>(std::cos(-1.0)), static_cast<float>(std::sin(-1.0)),
                         2.0F, -3.0F}));
}

TEST(Acrobot, WrapsAnglesIntoMinusPiToPi) {
  Acrobot env;
  env.set_state(std::vector<double>{kPi - 0.01, -kPi + 0.01, 3.0, -3.0});
  env.step(1);
  const auto state = env.state();
  EXPECT_LT(state[0], 0.0) << "theta1 crossed +pi and wrapped";
  EXPECT_GT(state[1], 0.0) << "theta2 crossed -pi and wrapped";
  EXPECT_GE(state[0], -kPi);
  EXPECT_LE(state[1], kPi);
}

TEST(Acrobot, ClipsTheVelocitiesToFourPiAndNinePi) {
  Acrobot env;
  env.set_state(std::vector<double>{0.0, 0.0, 40.0, -90.0});
  env.step(1);
  EXPECT_EQ(env.state()[2], 4 * kPi);
  EXPECT_EQ(env.state()[3], -9 * kPi);
}

TEST(Acrobot, PaysMinusOnePerStepAndZeroWhenTheTipIsAboveTheBar) {
  Acrobot env;
  env.set_state(std::vector<double>{0.0, 0.0, 0.0, 0.0});
  const StepResult hanging = env.step(1);
  EXPECT_FALSE(hanging.terminated);
  EXPECT_EQ(hanging.reward, -1.0);
  env.set_state(std::vector<double>{kPi, 0.0, 0.0, 0.0});
  const StepResult upright = env.step(1);
  EXPECT_TRUE(upright.terminated);
  EXPECT_EQ(upright.reward, 0.0);
}

TEST(Acrobot, InfoCallsTheTerminatingStepTheGoal) {
  Acrobot env;
  env.set_state(std::vector<double>{0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(env.step(1).info.goal_reached, false);
  env.set_state(std::vector<double>{kPi, 0.0, 0.0, 0.0});
  EXPECT_EQ(env.step(1).info.goal_reached, true);
}

TEST(Acrobot, NipsDynamicsDropTheBookEquationsVelocityTerm) {
  const std::vector<double> swinging{0.3, 0.2, 2.0, -1.0};
  Acrobot book;
  Acrobot nips({.dynamics = AcrobotConfig::Dynamics::nips});
  book.set_state(swinging);
  nips.set_state(swinging);
  book.step(2);
  nips.step(2);
  EXPECT_NE(book.state(), nips.state());
  const auto from_option = make_env("Acrobot-v1", {{"book_or_nips", "nips"}});
  from_option->reset(0);
  from_option->restorable()->set_state(swinging);
  from_option->step(2);
  EXPECT_EQ(from_option->state(), nips.state());
}

TEST(Acrobot, RejectsAnUnknownDynamicsOption) {
  EXPECT_THAT(
      [] {
        make_env("Acrobot-v1", {{"book_or_nips", "paper"}});
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("Acrobot-v1"), HasSubstr("book_or_nips=paper"))));
}

TEST(Acrobot, RejectsAnActionOutsideItsSpace) {
  Acrobot env;
  env.reset(0);
  EXPECT_THAT([&] { env.step(3); },
              ThrowsMessage<Error>("action 3 is outside Acrobot-v1's action space {0, 1, 2}"));
}

}  // namespace
}  // namespace hdrl

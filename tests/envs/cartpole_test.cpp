#include "hdrl/envs/cartpole.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kThetaThreshold = 0.20943951023931953;

TEST(CartPole, HasGymnasiumsSpaces) {
  const CartPole env;
  EXPECT_EQ(env.action_space().n, 2);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(env.observation_space().high, (std::vector<float>{4.8F, inf, 0.41887903F, inf}));
  EXPECT_EQ(env.observation_space().low, (std::vector<float>{-4.8F, -inf, -0.41887903F, -inf}));
}

TEST(CartPole, ObservationIsTheFloat32CastOfTheFloat64State) {
  CartPole env;
  const std::vector<double> state{0.1, -0.2, 0.03, 1.0 / 3.0};
  env.set_state(state);
  EXPECT_EQ(env.state(), state);
  EXPECT_EQ(env.current_observation(),
            (Observation{0.1F, -0.2F, 0.03F, static_cast<float>(1.0 / 3.0)}));
}

TEST(CartPole, TerminationTestsTheFloat64StateNotTheObservation) {
  CartPole env;
  // x rounds up to 2.4f, which is above 2.4, but the float64 x is inside the track.
  const double x = 2.4 - 1e-12;
  env.set_state(std::vector<double>{x, 0.0, 0.0, 0.0});
  const StepResult result = env.step(1);
  EXPECT_GT(static_cast<double>(result.observation[0]), 2.4);
  EXPECT_FALSE(result.terminated);
}

TEST(CartPole, TerminatesJustBeyondTheTwelveDegreeThreshold) {
  CartPole env;
  env.set_state(std::vector<double>{0.0, 0.0, std::nextafter(kThetaThreshold, 1.0), 0.0});
  EXPECT_TRUE(env.step(0).terminated);
  env.set_state(std::vector<double>{0.0, 0.0, kThetaThreshold, 0.0});
  EXPECT_FALSE(env.step(0).terminated) << "theta equal to the threshold is inside (strict test)";
}

TEST(CartPole, PaysOneOnEveryStepIncludingTheTerminatingOneThenZero) {
  CartPole env;
  env.reset(0);
  EXPECT_EQ(env.step(1).reward, 1.0);
  env.set_state(std::vector<double>{2.4, 1.0, 0.0, 0.0});
  const StepResult last = env.step(1);
  EXPECT_TRUE(last.terminated);
  EXPECT_EQ(last.reward, 1.0);
  const StepResult beyond = env.step(1);
  EXPECT_TRUE(beyond.terminated);
  EXPECT_EQ(beyond.reward, 0.0);
}

TEST(CartPole, FillsNoInfoBecauseItsFlagsSayEverything) {
  CartPole env;
  env.reset(0);
  const StepInfo info = env.step(1).info;
  EXPECT_FALSE(info.goal_reached || info.landed || info.furthest_state);
}

TEST(CartPole, SuttonBartoRewardPaysZeroThenMinusOneOnTermination) {
  CartPole env({.sutton_barto_reward = true});
  env.reset(0);
  EXPECT_EQ(env.step(1).reward, 0.0);
  env.set_state(std::vector<double>{2.4, 1.0, 0.0, 0.0});
  EXPECT_EQ(env.step(1).reward, -1.0);
  EXPECT_EQ(env.step(1).reward, -1.0);
}

TEST(CartPole, ResetClearsTheEndedEpisodeSoTerminationPaysAgain) {
  CartPole env;
  env.reset(0);
  env.set_state(std::vector<double>{2.4, 1.0, 0.0, 0.0});
  env.step(1);
  env.reset(1);
  env.set_state(std::vector<double>{2.4, 1.0, 0.0, 0.0});
  EXPECT_EQ(env.step(1).reward, 1.0);
}

TEST(CartPole, EulerMovesWithTheOldVelocitySemiImplicitWithTheNewOne) {
  const std::vector<double> resting{0.5, 0.0, 0.0, 0.0};
  CartPole euler;
  euler.set_state(resting);
  euler.step(1);
  EXPECT_EQ(euler.state()[0], 0.5);
  EXPECT_GT(euler.state()[1], 0.0);

  CartPole semi_implicit({.integrator = CartPoleConfig::Integrator::semi_implicit_euler});
  semi_implicit.set_state(resting);
  semi_implicit.step(1);
  EXPECT_EQ(semi_implicit.state()[0], 0.5 + 0.02 * semi_implicit.state()[1]);
  EXPECT_GT(semi_implicit.state()[0], 0.5);
}

TEST(CartPole, RejectsAnActionOutsideItsSpaceNamingIt) {
  CartPole env;
  env.reset(0);
  EXPECT_THAT([&] { env.step(5); },
              ThrowsMessage<Error>("action 5 is outside CartPole-v1's action space {0, 1}"));
  EXPECT_THROW(env.step(-1), Error);
}

TEST(CartPole, RejectsAStateOfTheWrongLength) {
  CartPole env;
  EXPECT_THAT(
      [&] {
        env.set_state(std::vector<double>{1.0, 2.0, 3.0});
      },
      ThrowsMessage<Error>(HasSubstr("CartPole-v1's state has 4 values, got 3")));
}

TEST(CartPoleOptions, SuttonBartoRewardIsReadAsTrueOrFalse) {
  const auto env = make_env("CartPole-v1", {{"sutton_barto_reward", "true"}});
  env->reset(0);
  EXPECT_EQ(env->step(0).reward, 0.0);
  EXPECT_THAT(
      [] {
        make_env("CartPole-v1", {{"sutton_barto_reward", "yes"}});
      },
      ThrowsMessage<Error>(HasSubstr("sutton_barto_reward=yes")));
}

TEST(CartPoleOptions, AnyIntegratorButEulerIsSemiImplicitExceptAnEmptyValue) {
  const auto semi = make_env("CartPole-v1", {{"kinematics_integrator", "semi-implicit euler"}});
  const auto other = make_env("CartPole-v1", {{"kinematics_integrator", "anything"}});
  const auto euler = make_env("CartPole-v1", {{"kinematics_integrator", "euler"}});
  for (Env* env : {semi.get(), other.get(), euler.get()}) {
    env->reset(0);
    env->restorable()->set_state(std::vector<double>{0.5, 0.0, 0.0, 0.0});
    env->step(1);
  }
  EXPECT_GT(semi->state()[0], 0.5);
  EXPECT_EQ(other->state(), semi->state());
  EXPECT_EQ(euler->state()[0], 0.5);
  EXPECT_THAT(
      [] {
        make_env("CartPole-v1", {{"kinematics_integrator", ""}});
      },
      ThrowsMessage<Error>(HasSubstr("kinematics_integrator")));
}

TEST(CartPoleOptions, AnUnknownOptionIsAnErrorNamingItAndTheEnvironment) {
  EXPECT_THAT(
      [] {
        make_env("CartPole-v1", {{"gravity", "1.6"}});
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("CartPole-v1"), HasSubstr("gravity"),
                                 HasSubstr("kinematics_integrator, sutton_barto_reward"))));
}

}  // namespace
}  // namespace hdrl

#include "hdrl/envs/chain.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class ChainOfLength : public ::testing::TestWithParam<int> {};

TEST_P(ChainOfLength, AlwaysMovingRightEarnsExactlyTenAndIsTruncatedAfterNPlusEightSteps) {
  const int n = GetParam();
  const auto env = make_env("Chain-" + std::to_string(n));
  env->reset(0);
  double episode_return = 0.0;
  for (int step = 1; step <= n + 8; ++step) {
    const StepResult result = env->step(1);
    episode_return += result.reward;
    EXPECT_FALSE(result.terminated) << "step " << step;
    EXPECT_EQ(result.truncated, step == n + 8) << "step " << step;
  }
  EXPECT_EQ(episode_return, 10.0);
}

INSTANTIATE_TEST_SUITE_P(Lengths, ChainOfLength, ::testing::Values(2, 10, 20),
                         [](const ::testing::TestParamInfo<int>& n) {
                           return "N" + std::to_string(n.param);
                         });

TEST(Chain, StartsInStateTwoWithAThermometerObservation) {
  Chain env(5);
  EXPECT_EQ(env.reset(), (Observation{1, 1, 0, 0, 0}));
  EXPECT_EQ(env.state(), (std::vector<double>{2.0}));
  EXPECT_EQ(env.step(1).observation, (Observation{1, 1, 1, 0, 0}));
  EXPECT_EQ(env.observation_space().size(), 5U);
  EXPECT_EQ(env.action_space().n, 2);
}

TEST(Chain, MovingLeftInTheFirstStatePaysOneThousandthAndStays) {
  Chain env(4);
  env.reset();
  EXPECT_EQ(env.step(0).reward, 0.0);
  const StepResult at_end = env.step(0);
  EXPECT_EQ(at_end.reward, 0.001);
  EXPECT_EQ(at_end.observation, (Observation{1, 0, 0, 0}));
  EXPECT_EQ(env.state(), (std::vector<double>{1.0}));
}

TEST(Chain, OnlyMovingRightInTheLastStatePays) {
  Chain env(3);
  env.reset();
  EXPECT_EQ(env.step(1).reward, 0.0) << "arriving in state N pays nothing";
  EXPECT_EQ(env.step(1).reward, 1.0);
  EXPECT_EQ(env.state(), (std::vector<double>{3.0}));
  EXPECT_EQ(env.step(0).reward, 0.0);
}

TEST(Chain, InfoTracksTheFurthestStateAndTheGoalAtTheRightEnd) {
  Chain env(4);
  env.reset();
  const std::vector<int> actions{1, 0, 0, 1, 1, 1, 0, 1};
  const std::vector<int> furthest{3, 3, 3, 3, 3, 4, 4, 4};
  const std::vector<bool> at_goal{false, false, false, false, false, true, false, true};
  for (std::size_t k = 0; k < actions.size(); ++k) {
    SCOPED_TRACE(k);
    const StepResult result = env.step(actions[k]);
    EXPECT_EQ(result.info.furthest_state, furthest[k]);
    EXPECT_EQ(result.info.goal_reached, at_goal[k]);
  }
  env.reset();
  EXPECT_EQ(env.step(0).info.furthest_state, 2) << "the reset starts a new record";
  env.set_state(std::vector<double>{1.0});
  EXPECT_EQ(env.step(0).info.furthest_state, 1) << "so does a restored state";
}

TEST(Chain, ResetReturnsToTheStartWhateverTheSeed) {
  Chain env(6);
  env.reset(1);
  env.step(1);
  env.step(1);
  env.reset(99);
  EXPECT_EQ(env.state(), (std::vector<double>{2.0}));
}

TEST(Chain, SetStateAcceptsOnlyAnIndexOfTheChain) {
  Chain env(4);
  env.set_state(std::vector<double>{4.0});
  EXPECT_EQ(env.current_observation(), (Observation{1, 1, 1, 1}));
  EXPECT_THROW(env.set_state(std::vector<double>{0.0}), Error);
  EXPECT_THROW(env.set_state(std::vector<double>{5.0}), Error);
  EXPECT_THROW(env.set_state(std::vector<double>{2.5}), Error);
  EXPECT_THROW(env.set_state(std::vector<double>{2.0, 3.0}), Error);
}

TEST(Chain, RejectsAnActionOutsideItsSpace) {
  Chain env(10);
  env.reset();
  EXPECT_THAT([&] { env.step(2); },
              ThrowsMessage<Error>("action 2 is outside Chain-10's action space {0, 1}"));
}

TEST(ChainNames, ANameWithoutAValidLengthIsAClearError) {
  EXPECT_THAT([] { make_env("Chain-1"); }, ThrowsMessage<Error>(HasSubstr("2 to")));
  EXPECT_THAT([] { make_env("Chain-x"); }, ThrowsMessage<Error>(HasSubstr("'Chain-x'")));
  EXPECT_THAT([] { make_env("Chain-"); }, ThrowsMessage<Error>(HasSubstr("'Chain-'")));
  EXPECT_THROW(make_env("Chain-10x"), Error);
  EXPECT_THROW(make_env("Chain--5"), Error);
  EXPECT_THROW(make_env("Chain-99999999999"), Error);
}

TEST(ChainNames, ChainTakesNoOptions) {
  EXPECT_THAT(
      [] {
        make_env("Chain-10", {{"slip", "0.1"}});
      },
      ThrowsMessage<Error>(
          AllOf(HasSubstr("Chain-10"), HasSubstr("slip"), HasSubstr("takes no options"))));
}

}  // namespace
}  // namespace hdrl

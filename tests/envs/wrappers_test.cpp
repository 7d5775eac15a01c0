#include "hdrl/envs/wrappers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Counts its steps, pays 3 per step and terminates on step `terminal_step`, which its info calls
// the goal.
class CountingEnv final : public Env, public StateRestorable {
 public:
  explicit CountingEnv(int terminal_step) : terminal_step_(terminal_step) {}

  Observation reset(std::optional<std::uint64_t> /*seed*/) override {
    count_ = 0;
    return current_observation();
  }
  StepResult step(int /*action*/) override {
    ++count_;
    const bool goal = count_ == terminal_step_;
    return {current_observation(), 3.0, goal, false, {.goal_reached = goal}};
  }
  const BoxSpace& observation_space() const override { return space_; }
  const DiscreteSpace& action_space() const override { return actions_; }
  std::vector<double> state() const override { return {static_cast<double>(count_)}; }
  Observation current_observation() const override { return {static_cast<float>(count_)}; }
  StateRestorable* restorable() override { return this; }
  void set_state(std::span<const double> state) override { count_ = static_cast<int>(state[0]); }

 private:
  int terminal_step_;
  int count_ = 0;
  BoxSpace space_{{0.0F}, {100.0F}};
  DiscreteSpace actions_{2};
};

TEST(TimeLimit, TruncatesOnTheStepThatReachesTheLimitAndNotBefore) {
  TimeLimit env(std::make_unique<CountingEnv>(-1), 3);
  env.reset();
  EXPECT_FALSE(env.step(0).truncated);
  EXPECT_FALSE(env.step(0).truncated);
  EXPECT_TRUE(env.step(0).truncated);
  EXPECT_TRUE(env.step(0).truncated) << "stepping on past the limit stays truncated";
}

TEST(TimeLimit, CountsFromTheLastResetAndIgnoresSetState) {
  TimeLimit env(std::make_unique<CountingEnv>(-1), 2);
  env.reset();
  env.step(0);
  env.reset();
  EXPECT_FALSE(env.step(0).truncated);
  env.restorable()->set_state(std::vector<double>{0.0});
  EXPECT_TRUE(env.step(0).truncated);
  EXPECT_EQ(env.elapsed_steps(), 2);
}

TEST(TimeLimit, KeepsTerminatedSoBothFlagsCanBeSet) {
  TimeLimit env(std::make_unique<CountingEnv>(2), 2);
  env.reset();
  env.step(0);
  const StepResult last = env.step(0);
  EXPECT_TRUE(last.terminated);
  EXPECT_TRUE(last.truncated);
  EXPECT_EQ(last.reward, 3.0);
}

TEST(TimeLimit, RejectsALimitBelowOne) {
  EXPECT_THROW(TimeLimit(std::make_unique<CountingEnv>(-1), 0), Error);
}

// The rewards of one episode from reset, up to the step that terminates or truncates it.
std::vector<double> episode_rewards(Env& env) {
  env.reset();
  std::vector<double> rewards;
  StepResult result;
  do {
    result = env.step(0);
    rewards.push_back(result.reward);
  } while (!result.terminated && !result.truncated);
  return rewards;
}

TEST(SparseReward, PaysNothingUntilTheTerminatingStepWhichPaysTheGoalReward) {
  SparseReward env(std::make_unique<CountingEnv>(3), 100.0);
  EXPECT_EQ(episode_rewards(env), (std::vector<double>{0.0, 0.0, 100.0}));
}

TEST(DelayedReward, PaysNothingUntilTheTerminatingStepWhichPaysTheWholeReturn) {
  DelayedReward env(std::make_unique<CountingEnv>(3));
  EXPECT_EQ(episode_rewards(env), (std::vector<double>{0.0, 0.0, 9.0}));
}

TEST(DelayedReward, OutsideATimeLimitPaysOnTheTruncatedStep) {
  DelayedReward env(std::make_unique<TimeLimit>(std::make_unique<CountingEnv>(-1), 4));
  EXPECT_EQ(episode_rewards(env), (std::vector<double>{0.0, 0.0, 0.0, 12.0}));
  EXPECT_EQ(env.step(0).reward, 3.0) << "past the limit, every step pays its own reward once";
}

TEST(DelayedReward, StartsEachEpisodeOwingNothing) {
  DelayedReward env(std::make_unique<CountingEnv>(2));
  env.reset();
  env.step(0);
  EXPECT_EQ(episode_rewards(env), (std::vector<double>{0.0, 6.0}))
      << "the step before the reset is not paid";
}

TEST(Wrappers, CarryTheInfoOfTheStepTheyWrapThrough) {
  TimeLimit env(std::make_unique<SparseReward>(std::make_unique<CountingEnv>(2), 7.0), 2);
  env.reset();
  EXPECT_EQ(env.step(0).info.goal_reached, false);
  const StepResult last = env.step(0);
  EXPECT_TRUE(last.truncated);
  EXPECT_EQ(last.reward, 7.0);
  EXPECT_EQ(last.info.goal_reached, true);
}

TEST(OrderEnforcing, StepBeforeTheFirstResetIsAnErrorNamingTheEnvironment) {
  OrderEnforcing env(std::make_unique<CountingEnv>(-1), "Counting-v0");
  EXPECT_THAT([&] { env.step(0); }, ThrowsMessage<Error>(HasSubstr("Counting-v0")));
  env.reset();
  EXPECT_EQ(env.step(0).reward, 3.0);
}

TEST(Wrappers, ComposeAndForwardStateObservationAndSpaces) {
  TimeLimit env(std::make_unique<SparseReward>(
                    std::make_unique<OrderEnforcing>(std::make_unique<CountingEnv>(2), "x"), 7.0),
                5);
  env.reset();
  EXPECT_EQ(env.step(0).reward, 0.0);
  EXPECT_EQ(env.step(0).reward, 7.0);
  EXPECT_EQ(env.state(), (std::vector<double>{2.0}));
  ASSERT_NE(env.restorable(), nullptr);
  env.restorable()->set_state(std::vector<double>{9.0});
  EXPECT_EQ(env.current_observation(), (Observation{9.0F}));
  EXPECT_EQ(env.action_space().n, 2);
  EXPECT_EQ(env.observation_space().size(), 1U);
}

}  // namespace
}  // namespace hdrl

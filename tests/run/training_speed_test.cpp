#include "hdrl/run/training_speed.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "../support/error_of.hpp"
#include "../support/scripted_run.hpp"

namespace hdrl {
namespace {

using Clock = std::chrono::steady_clock;
using testing::ScriptedAgent;
using testing::ScriptedEnv;

// ScriptedAgent that notes the time of every act, so that a test can tell which steps fell
// inside the timed span.
class ClockedAgent final : public Agent {
 public:
  void on_episode_start() override { agent.on_episode_start(); }
  int act(std::span<const float> observation) override {
    acted_at.push_back(Clock::now());
    return agent.act(observation);
  }
  int greedy_act(std::span<const float> observation) override {
    return agent.greedy_act(observation);
  }
  void observe(const Transition& transition) override { agent.observe(transition); }
  void on_episode_end() override { agent.on_episode_end(); }
  void save(ByteWriter& out) const override { agent.save(out); }
  void load(ByteReader& in) override { agent.load(in); }

  ScriptedAgent agent;
  std::vector<Clock::time_point> acted_at;
};

TEST(TimeTraining, TrainsTheWarmUpAndTheTimedStepsAsOneRunFromTheSeed) {
  ScriptedEnv env(4);
  ScriptedAgent agent;
  const TrainingSpeed speed = time_training(env, agent, 6, 10, 3);
  EXPECT_EQ(speed.timed_steps, 10);
  EXPECT_EQ(agent.transitions.size(), 16U);
  EXPECT_EQ(agent.ends, 4) << "the episode under way at the warm-up's end goes on";
  ASSERT_FALSE(env.seeds.empty());
  EXPECT_EQ(env.seeds.front(), 3U);
  EXPECT_EQ(std::count(env.seeds.begin(), env.seeds.end(), std::nullopt),
            static_cast<long>(env.seeds.size()) - 1)
      << "seeded once, at the start";
}

TEST(TimeTraining, TimesOnlyTheStepsAfterTheWarmUp) {
  ScriptedEnv env(4);
  ClockedAgent agent;
  // A warm-up far longer than the timed steps, so that timing it too could not go unseen.
  const TrainingSpeed speed = time_training(env, agent, 2000, 10, 3);
  const Clock::time_point returned = Clock::now();
  ASSERT_EQ(agent.acted_at.size(), 2010U);
  // The clock starts between the warm-up's last act and the first timed one, and stops after
  // the last timed act, before the call returns.
  auto seconds = [](Clock::time_point from, Clock::time_point to) {
    return std::chrono::duration<double>(to - from).count();
  };
  EXPECT_LE(speed.seconds, seconds(agent.acted_at[1999], returned));
  EXPECT_GE(speed.seconds, seconds(agent.acted_at[2000], agent.acted_at[2009]));
  EXPECT_GT(speed.seconds, 0.0);
  EXPECT_DOUBLE_EQ(speed.steps_per_second(), 10 / speed.seconds);
}

TEST(TimeTraining, WithoutAWarmUpTimesEveryStep) {
  ScriptedEnv env(4);
  ScriptedAgent agent;
  const TrainingSpeed speed = time_training(env, agent, 0, 9, 3);
  EXPECT_EQ(speed.timed_steps, 9);
  EXPECT_EQ(agent.transitions.size(), 9U);
  EXPECT_GT(speed.seconds, 0.0);
}

TEST(TimeTraining, NamesANegativeWarmUpAndTimedStepsThatAreNotPositive) {
  ScriptedEnv env(4);
  ScriptedAgent agent;
  EXPECT_EQ(testing::error_of([&] { time_training(env, agent, -1, 10, 3); }),
            "the warm-up must not be negative, got -1 steps");
  EXPECT_EQ(testing::error_of([&] { time_training(env, agent, 5, 0, 3); }),
            "the timed steps must be positive, got 0");
  EXPECT_TRUE(agent.transitions.empty());
}

}  // namespace
}  // namespace hdrl

#include "hdrl/run/train_loop.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

// An environment whose episodes last `length` steps and end terminated or truncated by turns.
class ScriptedEnv final : public Env {
 public:
  explicit ScriptedEnv(int length) : length_(length) {}
  Observation reset(std::optional<std::uint64_t> seed) override {
    seeds.push_back(seed);
    t_ = 0;
    return {0.0F};
  }
  StepResult step(int action) override {
    ++t_;
    const bool end = t_ == length_;
    const bool terminal_episode = seeds.size() % 2 == 1;
    return {
        {static_cast<float>(t_)}, 1.0 + action, end && terminal_episode, end && !terminal_episode};
  }
  const BoxSpace& observation_space() const override { return space_; }
  const DiscreteSpace& action_space() const override { return actions_; }
  std::vector<double> state() const override { return {static_cast<double>(t_)}; }
  Observation current_observation() const override { return {static_cast<float>(t_)}; }

  std::vector<std::optional<std::uint64_t>> seeds;

 private:
  int length_;
  int t_ = 0;
  BoxSpace space_{{0.0F}, {100.0F}};
  DiscreteSpace actions_{2};
};

class RecordingAgent final : public Agent {
 public:
  void on_episode_start() override { ++starts; }
  int act(std::span<const float>) override { return 1; }
  void observe(const Transition& transition) override { transitions.push_back(transition); }
  void on_episode_end() override { ++ends; }

  int starts = 0;
  int ends = 0;
  std::vector<Transition> transitions;
};

TEST(RunTraining, RecordsEveryFinishedEpisode) {
  ScriptedEnv env(3);
  RecordingAgent agent;
  std::vector<EpisodeRecord> episodes;
  const RunTotals totals = run_training(env, agent, {.episodes = 4}, 7,
                                        [&](const EpisodeRecord& e) { episodes.push_back(e); });
  ASSERT_EQ(episodes.size(), 4U);
  EXPECT_EQ(totals.episodes, 4);
  EXPECT_EQ(totals.total_steps, 12);
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    EXPECT_EQ(episodes[i].episode, static_cast<long long>(i) + 1);
    EXPECT_EQ(episodes[i].length, 3);
    EXPECT_DOUBLE_EQ(episodes[i].episode_return, 6.0);  // reward 1 + action 1, three steps
    EXPECT_EQ(episodes[i].total_steps, 3 * (static_cast<long long>(i) + 1));
  }
  EXPECT_EQ(agent.starts, 4);
  EXPECT_EQ(agent.ends, 4);
}

TEST(RunTraining, SeedsOnlyTheFirstReset) {
  ScriptedEnv env(2);
  RecordingAgent agent;
  run_training(env, agent, {.episodes = 3}, 42, nullptr);
  ASSERT_GE(env.seeds.size(), 3U);
  EXPECT_EQ(env.seeds[0], std::optional<std::uint64_t>(42));
  EXPECT_EQ(env.seeds[1], std::nullopt);
  EXPECT_EQ(env.seeds[2], std::nullopt);
}

TEST(RunTraining, PassesTerminatedAndTruncatedApart) {
  ScriptedEnv env(2);
  RecordingAgent agent;
  run_training(env, agent, {.episodes = 2}, 0, nullptr);
  ASSERT_EQ(agent.transitions.size(), 4U);
  EXPECT_TRUE(agent.transitions[1].terminated);
  EXPECT_FALSE(agent.transitions[1].truncated);
  EXPECT_FALSE(agent.transitions[3].terminated);
  EXPECT_TRUE(agent.transitions[3].truncated);
  EXPECT_FALSE(agent.transitions[0].terminated || agent.transitions[0].truncated);
}

TEST(RunTraining, StopsAtTheStepLimitWithoutRecordingTheCutEpisode) {
  ScriptedEnv env(4);
  RecordingAgent agent;
  std::vector<EpisodeRecord> episodes;
  const RunTotals totals = run_training(env, agent, {.steps = 10}, 0,
                                        [&](const EpisodeRecord& e) { episodes.push_back(e); });
  EXPECT_EQ(totals.total_steps, 10);
  EXPECT_EQ(totals.episodes, 2);
  EXPECT_EQ(episodes.size(), 2U);
}

TEST(RunTraining, NeedsALimit) {
  ScriptedEnv env(4);
  RecordingAgent agent;
  EXPECT_THROW(run_training(env, agent, {}, 0, nullptr), Error);
}

}  // namespace
}  // namespace hdrl

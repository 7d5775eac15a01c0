#include "hdrl/run/train_loop.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "../support/error_of.hpp"
#include "../support/scripted_run.hpp"
#include "hdrl/envs/wrappers.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using testing::ScriptedAgent;
using testing::ScriptedEnv;

// ScriptedEnv whose reward at one step of the whole run is not a number.
class NanRewardAt final : public EnvWrapper {
 public:
  NanRewardAt(int episode_length, int bad_step)
      : EnvWrapper(std::make_unique<ScriptedEnv>(episode_length)), bad_step_(bad_step) {}
  StepResult step(int action) override {
    StepResult result = EnvWrapper::step(action);
    if (++steps_ == bad_step_) result.reward = std::numeric_limits<double>::quiet_NaN();
    return result;
  }

 private:
  int bad_step_;
  int steps_ = 0;
};

TEST(RunTraining, NamesTheEpisodeAndStepOfANanRewardAfterRecordingTheEpisodesBefore) {
  NanRewardAt env(3, 5);
  ScriptedAgent agent;
  std::vector<EpisodeRecord> episodes;
  EXPECT_EQ(testing::error_of([&] {
              run_training(env, agent, {.episodes = 4}, 7,
                           [&](const EpisodeRecord& e) { episodes.push_back(e); });
            }),
            "episode 2, step 2: the environment's reward is nan");
  EXPECT_EQ(episodes.size(), 1U);
  EXPECT_EQ(agent.transitions.size(), 4U) << "the bad step never reaches the agent";
}

TEST(RunTraining, StopsBetweenEpisodesBeforeTheNextResetWhenAskedTo) {
  ScriptedEnv env(3);
  ScriptedAgent agent;
  std::vector<long long> asked;
  const RunTotals totals = run_training(env, agent, {.episodes = 10}, 7, nullptr, {},
                                        {.go_on = [&](const RunTotals& so_far) {
                                          asked.push_back(so_far.episodes);
                                          return so_far.episodes < 2;
                                        }});
  EXPECT_EQ(totals.episodes, 2);
  EXPECT_EQ(asked, (std::vector<long long>{1, 2}));
  EXPECT_EQ(env.seeds.size(), 2U) << "no reset after the run stopped";
}

TEST(RunTraining, AResumedRunContinuesItsTotalsFromAnUnseededReset) {
  ScriptedEnv env(3);
  ScriptedAgent agent;
  std::vector<EpisodeRecord> episodes;
  const RunTotals totals = run_training(
      env, agent, {.episodes = 5}, 7, [&](const EpisodeRecord& e) { episodes.push_back(e); }, {},
      {.resumed_from = RunTotals{.episodes = 3, .total_steps = 9, .wall_seconds = 100.0}});
  EXPECT_EQ(totals.episodes, 5);
  EXPECT_EQ(totals.total_steps, 15);
  ASSERT_EQ(episodes.size(), 2U);
  EXPECT_EQ(episodes[0].episode, 4);
  EXPECT_EQ(episodes[0].total_steps, 12);
  EXPECT_GE(episodes[0].wall_seconds, 100.0);
  EXPECT_EQ(env.seeds.front(), std::nullopt) << "the restored generator goes on";
}

TEST(RunTraining, RecordsEveryFinishedEpisode) {
  ScriptedEnv env(3);
  ScriptedAgent agent;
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

TEST(RunTraining, CallsTheStepHookAfterEveryNthStepWithTheTotalsSoFar) {
  ScriptedEnv env(3);
  ScriptedAgent agent;
  std::vector<std::pair<long long, long long>> calls;  // (steps, finished episodes)
  run_training(env, agent, {.episodes = 4}, 7, nullptr,
               {.every = 5, .call = [&](const RunTotals& totals) {
                  calls.emplace_back(totals.total_steps, totals.episodes);
                  // The agent has observed the step before the hook runs.
                  EXPECT_EQ(static_cast<long long>(agent.transitions.size()), totals.total_steps);
                }});
  // 12 steps in episodes of 3: step 5 is in episode 2, step 10 in episode 4.
  EXPECT_EQ(calls, (std::vector<std::pair<long long, long long>>{{5, 1}, {10, 3}}));
  calls.clear();
  ScriptedAgent second;
  run_training(env, second, {.episodes = 2}, 7, nullptr,
               {.every = 3, .call = [&](const RunTotals& totals) {
                  calls.emplace_back(totals.total_steps, totals.episodes);
                }});
  // Steps 3 and 6 end episodes 1 and 2: each call counts the episode it ended.
  EXPECT_EQ(calls, (std::vector<std::pair<long long, long long>>{{3, 1}, {6, 2}}));
}

TEST(RunTraining, SeedsOnlyTheFirstReset) {
  ScriptedEnv env(2);
  ScriptedAgent agent;
  run_training(env, agent, {.episodes = 3}, 42, nullptr);
  ASSERT_GE(env.seeds.size(), 3U);
  EXPECT_EQ(env.seeds[0], std::optional<std::uint64_t>(42));
  EXPECT_EQ(env.seeds[1], std::nullopt);
  EXPECT_EQ(env.seeds[2], std::nullopt);
}

TEST(RunTraining, PassesTerminatedAndTruncatedApart) {
  ScriptedEnv env(2);
  ScriptedAgent agent;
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
  ScriptedAgent agent;
  std::vector<EpisodeRecord> episodes;
  const RunTotals totals = run_training(env, agent, {.steps = 10}, 0,
                                        [&](const EpisodeRecord& e) { episodes.push_back(e); });
  EXPECT_EQ(totals.total_steps, 10);
  EXPECT_EQ(totals.episodes, 2);
  EXPECT_EQ(episodes.size(), 2U);
  EXPECT_EQ(agent.starts, 3);
  EXPECT_EQ(agent.ends, 2) << "the cut episode did not end";
  EXPECT_EQ(agent.transitions.size(), 10U);
}

TEST(RunTraining, StopsAtTheEpisodeLimitWithStepsToSpare) {
  ScriptedEnv env(4);
  ScriptedAgent agent;
  const RunTotals totals = run_training(env, agent, {.episodes = 2, .steps = 100}, 0, nullptr);
  EXPECT_EQ(totals.episodes, 2);
  EXPECT_EQ(totals.total_steps, 8);
}

TEST(RunTraining, StopsAfterTheFirstEpisodeStopWhenAccepts) {
  ScriptedEnv env(2);
  ScriptedAgent agent({1, 0, 0, 1, 1});  // returns 4, 2, 2, 4, 4
  std::vector<long long> asked;
  const RunLimits limits{.episodes = 10, .stop_when = [&](const EpisodeRecord& e) {
                           asked.push_back(e.episode);
                           return e.episode > 1 && e.episode_return == 4.0;
                         }};
  std::vector<long long> recorded;
  const RunTotals totals = run_training(
      env, agent, limits, 0, [&](const EpisodeRecord& e) { recorded.push_back(e.episode); });
  EXPECT_EQ(totals.episodes, 4);
  EXPECT_EQ(asked, (std::vector<long long>{1, 2, 3, 4}));
  EXPECT_EQ(recorded, asked) << "the accepted episode is recorded too";
}

TEST(RunTraining, NeedsALimit) {
  ScriptedEnv env(4);
  ScriptedAgent agent;
  EXPECT_THROW(run_training(env, agent, {}, 0, nullptr), Error);
}

}  // namespace
}  // namespace hdrl

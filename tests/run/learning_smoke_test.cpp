// BQHD with CartPole's defaults learns to balance within a bounded number of episodes.

#include <gtest/gtest.h>

#include "hdrl/agents/make_agent.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/train_loop.hpp"

namespace hdrl {
namespace {

TEST(LearningSmoke, BqhdReachesAMovingAverageOf195OnCartPole) {
  constexpr long long kEpisodeBudget = 300;
  constexpr std::uint64_t kSeed = 0;
  auto env = make_env("CartPole-v1");
  Config config = preset_for("bqhd");
  apply_task_defaults(config, "CartPole-v1", "bqhd");
  auto agent = make_agent("bqhd", config, 4, 2, kSeed);
  MovingAverage average(20);
  double best_average = 0.0;
  long long solved_at = 0;
  const RunLimits limits{.episodes = kEpisodeBudget, .stop_when = [&](const EpisodeRecord& e) {
                           average.add(e.episode_return);
                           if (e.episode < 20) return false;
                           best_average = std::max(best_average, average.mean());
                           if (average.mean() >= 195.0) solved_at = e.episode;
                           return solved_at > 0;
                         }};
  const RunTotals totals = run_training(*env, *agent, limits, kSeed, nullptr);
  EXPECT_GT(solved_at, 0) << "best 20-episode average " << best_average << " after "
                          << totals.episodes << " episodes";
}

}  // namespace
}  // namespace hdrl

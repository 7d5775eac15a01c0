#pragma once

// Trains an agent with its preset and CartPole's defaults until the moving average of its returns
// reaches 195 (the learning tests' "balances the pole"), within an episode budget.

#include <algorithm>
#include <cstdint>
#include <ostream>
#include <string>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/train_loop.hpp"

namespace hdrl::testing {

struct CartPoleLearning {
  long long solved_at = 0;    // the episode the average reached 195 at; 0 if it never did
  double best_average = 0.0;  // how close a run that never reached it came
  long long episodes = 0;
};

// What a failing test prints.
inline std::ostream& operator<<(std::ostream& out, const CartPoleLearning& run) {
  return out << "best " << kAverageWindow << "-episode average " << run.best_average << " after "
             << run.episodes << " episodes";
}

inline CartPoleLearning learn_cartpole(const std::string& algo, std::uint64_t seed,
                                       long long episode_budget) {
  auto env = make_env("CartPole-v1");
  Config config = preset_for(algo);
  apply_task_defaults(config, "CartPole-v1", algo);
  auto agent = make_agent(algo, config, 4, 2, seed);
  MovingAverage average(kAverageWindow);
  CartPoleLearning run;
  const RunLimits limits{.episodes = episode_budget, .stop_when = [&](const EpisodeRecord& e) {
                           average.add(e.episode_return);
                           if (e.episode < static_cast<long long>(kAverageWindow)) return false;
                           run.best_average = std::max(run.best_average, average.mean());
                           if (average.mean() >= 195.0) run.solved_at = e.episode;
                           return run.solved_at > 0;
                         }};
  run.episodes = run_training(*env, *agent, limits, seed, nullptr).episodes;
  return run;
}

}  // namespace hdrl::testing

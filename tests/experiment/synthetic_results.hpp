#pragma once

// A small experiment and finished trials of it made up in memory, for the aggregate's tests:
// two algorithms on one chain, two seeds each, whose returns and times follow from the seed.

#include <nlohmann/json.hpp>
#include <vector>

#include "hdrl/experiment/aggregate.hpp"
#include "hdrl/experiment/experiment_spec.hpp"

namespace hdrl::testing {

inline ExperimentSpec small_chain_experiment() {
  return {.name = "chain",
          .description = "Two algorithms on a short chain",
          .sets = {},
          .algos = {"qhd", "bqhd"},
          .envs = {"Chain-10"},
          .episodes = 3,
          .steps = std::nullopt,
          .seeds = 2,
          .first_seed = 0,
          .jobs = std::nullopt,
          .solve = SolveRule{.min_return = 1.0, .count = 2},
          .variants = {Variant{.name = "default"}},
          .baseline = "",
          .variable = "",
          .plots = {"solved_vs_length"}};
}

// `wall` scales the times, which differ between two runs of the same trials.
inline std::vector<TrialResult> synthetic_results(const ExperimentSpec& spec, double wall = 1.0) {
  std::vector<TrialResult> results;
  for (const Trial& trial : spec.trials()) {
    const double seed = static_cast<double>(trial.seed);
    const nlohmann::json solved_episode =
        trial.seed == 0 ? nlohmann::json(nullptr) : nlohmann::json(3);
    results.push_back({.trial = trial,
                       .returns = {0.0, seed, 1.0 + seed},
                       .wall_seconds = {0.5 * wall, 1.0 * wall, 1.5 * wall},
                       .summary = {{"wall_seconds", 1.5 * wall},
                                   {"total_steps", 30 + trial.seed},
                                   {"episodes", 3},
                                   {"solved_episode", solved_episode}}});
  }
  return results;
}

}  // namespace hdrl::testing

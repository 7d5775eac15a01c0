#pragma once

// Greedy evaluation of a learning agent, as RL libraries report it beside training returns
// (Stable-Baselines3's EvalCallback; rl-zoo's published results are such episodes of a final
// agent): episodes on an environment of their own, acted through Agent::greedy_act alone, so
// that evaluating during training leaves the training run as it would have been.

#include <cstdint>
#include <optional>
#include <vector>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"

namespace hdrl {

// Every `every_steps` environment steps of training, `episodes` greedy episodes.
struct EvaluationPlan {
  long long every_steps = 0;
  int episodes = 10;
};

// One evaluation: when it ran (training steps and finished training episodes) and its returns.
struct EvaluationRecord {
  long long total_steps = 0;
  long long episodes = 0;
  double mean_return = 0.0;
  double min_return = 0.0;
  double max_return = 0.0;

  bool operator==(const EvaluationRecord&) const = default;
};

// The returns of `episodes` greedy episodes. The first reset takes `seed` when given; later
// ones continue the environment's generator, so successive evaluations meet new starts.
std::vector<double> evaluate_greedily(Env& env, Agent& agent, int episodes,
                                      std::optional<std::uint64_t> seed);

// The seed of an evaluation environment's first reset for a run of seed `run_seed`: a stream
// of its own, so that evaluation never replays the training environment's starts.
std::uint64_t evaluation_seed(std::uint64_t run_seed);

}  // namespace hdrl

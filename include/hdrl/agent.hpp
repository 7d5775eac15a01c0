#pragma once

// The agent interface. The runner drives it and knows nothing about HDC or neural networks.

#include <span>

#include "hdrl/env.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {

struct Transition {
  std::span<const float> observation;
  int action = 0;
  double reward = 0.0;
  std::span<const float> next_observation;
  bool terminated = false;  // no bootstrap beyond next_observation
  bool truncated = false;   // cut short: bootstraps like any other step
};

class Agent {
 public:
  virtual ~Agent() = default;

  virtual void on_episode_start() = 0;
  virtual int act(std::span<const float> observation) = 0;
  // The action of the policy learnt so far, for evaluation: no exploration, and nothing moved
  // that decides training (no generator, counter or schedule), so that evaluating between steps
  // leaves the training run as it would have been.
  virtual int greedy_act(std::span<const float> observation) = 0;
  // Stores the transition and trains when the schedule says so.
  virtual void observe(const Transition& transition) = 0;
  virtual void on_episode_end() = 0;

  // Everything that decides the agent's future: models, replay, generators, counters. An agent
  // made with the same config, sizes and seed and then loaded acts and learns from there as the
  // saved one would have. load throws hdrl::Error naming the field for state of another shape;
  // the agent is then half-loaded and must be discarded.
  virtual void save(ByteWriter& out) const = 0;
  virtual void load(ByteReader& in) = 0;
};

}  // namespace hdrl

#pragma once

// Gymnasium's heuristic(env, s) for LunarLander's discrete actions: a hand-tuned controller that
// steers toward the pad, holds a hover height that shrinks with the distance to it, and lets go
// once a leg touches. It reads the observation only.

#include <span>

#include "hdrl/agent.hpp"

namespace hdrl {

// The heuristic's action (0 no-op, 1 left, 2 main, 3 right) for an 8-value LunarLander
// observation. Throws hdrl::Error for another size.
int lunar_lander_heuristic_action(std::span<const float> observation);

// The heuristic as an agent for the runner: it acts and learns nothing.
class LunarLanderHeuristic final : public Agent {
 public:
  void on_episode_start() override {}
  int act(std::span<const float> observation) override {
    return lunar_lander_heuristic_action(observation);
  }
  int greedy_act(std::span<const float> observation) override { return act(observation); }
  void observe(const Transition& /*transition*/) override {}
  void on_episode_end() override {}
  // A fixed rule: nothing to save.
  void save(ByteWriter& /*out*/) const override {}
  void load(ByteReader& /*in*/) override {}
};

}  // namespace hdrl

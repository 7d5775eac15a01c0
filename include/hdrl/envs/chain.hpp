#pragma once

// The chain of Osband et al. (2016) as the BQHD paper modifies it: states 1..N in a row, start in
// state 2, action 0 moves left and 1 moves right. Moving left in state 1 pays 0.001, moving right
// in state N pays 1, every other move pays 0. The chain never terminates; the registry truncates
// it after N + 8 steps, so that the optimal return (N - 2 moves to reach N, then 10 paid moves)
// is exactly 10, the paper's optimum.

#include "hdrl/env.hpp"

namespace hdrl {

class Chain final : public Env, public StateRestorable, public Drawable {
 public:
  // Throws hdrl::Error for n < 2.
  explicit Chain(int n);

  int length() const { return n_; }

  // Deterministic: the seed is accepted and has no effect.
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  // Its info: goal_reached in state N, and the furthest state the episode has reached.
  StepResult step(int action) override;

  const BoxSpace& observation_space() const override { return observation_space_; }
  const DiscreteSpace& action_space() const override { return action_space_; }

  // {index}, the current state's number in 1..N.
  std::vector<double> state() const override;
  // Thermometer encoding, as bootstrapped DQN used: x_j = 1 for j <= index, else 0.
  Observation current_observation() const override;
  StateRestorable* restorable() override { return this; }
  void set_state(std::span<const double> state) override;
  // The N states in a row, left to right, the two paying ends marked and the agent's state
  // holding a dot.
  const Drawable* drawable() const override { return this; }
  Scene scene() const override;
  double frames_per_second() const override { return 4.0; }

 private:
  int n_;
  int index_ = 2;
  int furthest_ = 2;  // since the reset, or since the state was set
  BoxSpace observation_space_;
  DiscreteSpace action_space_{2};
};

}  // namespace hdrl

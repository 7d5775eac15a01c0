#pragma once

// Wrappers change one aspect of an environment and forward the rest, so they compose:
// TimeLimit(SparseReward(OrderEnforcing(Acrobot))) is Acrobot-sparse, and
// DelayedReward(TimeLimit(OrderEnforcing(LunarLander))) is LunarLander-delayed.

#include <memory>
#include <string>

#include "hdrl/env.hpp"

namespace hdrl {

class EnvWrapper : public Env {
 public:
  explicit EnvWrapper(std::unique_ptr<Env> inner);

  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(int action) override;
  const BoxSpace& observation_space() const override;
  const DiscreteSpace& action_space() const override;
  std::vector<double> state() const override;
  Observation current_observation() const override;
  // The wrapped environment's, so that a restored state bypasses the wrappers, as Gymnasium's
  // env.unwrapped.state = ... does.
  StateRestorable* restorable() override;
  // The wrapped environment's: no wrapper changes what the state looks like.
  const Drawable* drawable() const override;
  std::optional<Pcg64>* generator() override;

 protected:
  Env& inner() { return *inner_; }

 private:
  std::unique_ptr<Env> inner_;
};

// Gymnasium's TimeLimit: truncated once max_steps steps have been taken since the last reset.
// The inner terminated flag is kept, so both flags can be true on the same step.
class TimeLimit final : public EnvWrapper {
 public:
  // Throws hdrl::Error for max_steps < 1.
  TimeLimit(std::unique_ptr<Env> inner, int max_steps);

  int max_steps() const { return max_steps_; }
  int elapsed_steps() const { return elapsed_steps_; }

  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(int action) override;

 private:
  int max_steps_;
  int elapsed_steps_ = 0;
};

// The paper's sparse-reward variant: 0 on every step except the one that terminates, which
// pays goal_reward.
class SparseReward final : public EnvWrapper {
 public:
  SparseReward(std::unique_ptr<Env> inner, double goal_reward);

  StepResult step(int action) override;

 private:
  double goal_reward_;
};

// The whole return paid late: 0 on every step but the one that ends the episode (terminated
// or truncated), which pays the sum of the wrapped rewards since reset, added in double in step
// order. It must wrap the TimeLimit, not sit inside it: from inside, the step the time limit
// cuts short looks like any other, and a truncated episode's return would never be paid.
// A state restored through it leaves the sum as it is, as TimeLimit leaves its step count.
class DelayedReward final : public EnvWrapper {
 public:
  explicit DelayedReward(std::unique_ptr<Env> inner);

  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(int action) override;

 private:
  double unpaid_ = 0.0;
};

// Gymnasium's OrderEnforcing: step before the first reset is an error (hdrl::Error naming the
// environment), not a step from an arbitrary state.
class OrderEnforcing final : public EnvWrapper {
 public:
  OrderEnforcing(std::unique_ptr<Env> inner, std::string name);

  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(int action) override;

 private:
  std::string name_;
  bool has_reset_ = false;
};

}  // namespace hdrl

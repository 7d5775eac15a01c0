#include "hdrl/envs/wrappers.hpp"

#include <fmt/format.h>

#include <utility>

#include "hdrl/error.hpp"

namespace hdrl {

EnvWrapper::EnvWrapper(std::unique_ptr<Env> inner) : inner_(std::move(inner)) {
  if (!inner_) throw Error("a wrapper needs an environment to wrap");
}

Observation EnvWrapper::reset(std::optional<std::uint64_t> seed) { return inner_->reset(seed); }
StepResult EnvWrapper::step(int action) { return inner_->step(action); }
const BoxSpace& EnvWrapper::observation_space() const { return inner_->observation_space(); }
const DiscreteSpace& EnvWrapper::action_space() const { return inner_->action_space(); }
std::vector<double> EnvWrapper::state() const { return inner_->state(); }
Observation EnvWrapper::current_observation() const { return inner_->current_observation(); }
StateRestorable* EnvWrapper::restorable() { return inner_->restorable(); }
const Drawable* EnvWrapper::drawable() const { return inner_->drawable(); }
std::optional<Pcg64>* EnvWrapper::generator() { return inner_->generator(); }

TimeLimit::TimeLimit(std::unique_ptr<Env> inner, int max_steps)
    : EnvWrapper(std::move(inner)), max_steps_(max_steps) {
  if (max_steps < 1) throw Error(fmt::format("a time limit must be at least 1, got {}", max_steps));
}

Observation TimeLimit::reset(std::optional<std::uint64_t> seed) {
  elapsed_steps_ = 0;
  return EnvWrapper::reset(seed);
}

StepResult TimeLimit::step(int action) {
  StepResult result = EnvWrapper::step(action);
  ++elapsed_steps_;
  if (elapsed_steps_ >= max_steps_) result.truncated = true;
  return result;
}

SparseReward::SparseReward(std::unique_ptr<Env> inner, double goal_reward)
    : EnvWrapper(std::move(inner)), goal_reward_(goal_reward) {}

StepResult SparseReward::step(int action) {
  StepResult result = EnvWrapper::step(action);
  result.reward = result.terminated ? goal_reward_ : 0.0;
  return result;
}

DelayedReward::DelayedReward(std::unique_ptr<Env> inner) : EnvWrapper(std::move(inner)) {}

Observation DelayedReward::reset(std::optional<std::uint64_t> seed) {
  unpaid_ = 0.0;
  return EnvWrapper::reset(seed);
}

StepResult DelayedReward::step(int action) {
  StepResult result = EnvWrapper::step(action);
  unpaid_ += result.reward;
  const bool episode_ends = result.terminated || result.truncated;
  result.reward = episode_ends ? unpaid_ : 0.0;
  if (episode_ends) unpaid_ = 0.0;  // paid once: past a time limit every step ends one
  return result;
}

OrderEnforcing::OrderEnforcing(std::unique_ptr<Env> inner, std::string name)
    : EnvWrapper(std::move(inner)), name_(std::move(name)) {}

Observation OrderEnforcing::reset(std::optional<std::uint64_t> seed) {
  has_reset_ = true;
  return EnvWrapper::reset(seed);
}

StepResult OrderEnforcing::step(int action) {
  if (!has_reset_) throw Error(fmt::format("{}: step before the first reset", name_));
  return EnvWrapper::step(action);
}

}  // namespace hdrl

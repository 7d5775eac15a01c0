#include "hdrl/envs/chain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "checks.hpp"
#include "factories.hpp"
#include "hdrl/error.hpp"
#include "option_reader.hpp"

namespace hdrl {
namespace {

constexpr int kStart = 2;
constexpr double kLeftEndReward = 0.001;
constexpr double kRightEndReward = 1.0;

}  // namespace

Chain::Chain(int n) : n_(n) {
  if (n < 2) throw Error(fmt::format("a chain needs at least 2 states, got {}", n));
  const auto size = static_cast<std::size_t>(n);
  observation_space_.low.assign(size, 0.0F);
  observation_space_.high.assign(size, 1.0F);
}

Observation Chain::reset(std::optional<std::uint64_t> /*seed*/) {
  index_ = kStart;
  furthest_ = kStart;
  return current_observation();
}

StepResult Chain::step(int action) {
  envs_detail::check_action(action_space_, action, fmt::format("Chain-{}", n_));
  double reward = 0.0;
  if (action == 0) {
    if (index_ == 1) reward = kLeftEndReward;
    index_ = std::max(index_ - 1, 1);
  } else {
    if (index_ == n_) reward = kRightEndReward;
    index_ = std::min(index_ + 1, n_);
  }
  furthest_ = std::max(furthest_, index_);
  const StepInfo info{.goal_reached = index_ == n_, .furthest_state = furthest_};
  return {current_observation(), reward, false, false, info};
}

std::vector<double> Chain::state() const { return {static_cast<double>(index_)}; }

void Chain::set_state(std::span<const double> state) {
  const std::string name = fmt::format("Chain-{}", n_);
  envs_detail::check_state_size(state, 1, name);
  const double index = state[0];
  if (!(index >= 1 && index <= n_ && index == std::floor(index))) {
    throw Error(fmt::format("{}'s state is an index in 1..{}, got {}", name, n_, index));
  }
  index_ = static_cast<int>(index);
  furthest_ = index_;
}

Observation Chain::current_observation() const {
  Observation thermometer(static_cast<std::size_t>(n_), 0.0F);
  std::fill_n(thermometer.begin(), index_, 1.0F);
  return thermometer;
}

std::unique_ptr<Env> envs_detail::make_chain(const std::string& name, int n,
                                             const EnvOptions& options) {
  OptionReader(name, options).finish();
  return std::make_unique<Chain>(n);
}

}  // namespace hdrl

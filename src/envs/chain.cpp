#include "hdrl/envs/chain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "checks.hpp"
#include "factories.hpp"
#include "hdrl/error.hpp"
#include "option_reader.hpp"
#include "scene_shapes.hpp"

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

Scene Chain::scene() const {
  // State i sits at x = i, one unit apart.
  constexpr double kStateRadius = 0.35, kAgentRadius = 0.22;
  constexpr Colour kState{200, 200, 200}, kLeftEnd{230, 210, 150};
  Scene scene{.left = 0.5, .right = n_ + 0.5, .bottom = -1.5, .top = 1.5};
  scene.shapes.emplace_back(Polyline{
      .points = {{1.0, 0.0}, {static_cast<double>(n_), 0.0}}, .width = 0.05, .colour = kState});
  for (int i = 1; i <= n_; ++i) {
    // The right end pays 1 (the goal's yellow), the left end 0.001 (a paler one).
    const Colour fill = i == n_ ? envs_detail::kFlagYellow : i == 1 ? kLeftEnd : kState;
    scene.shapes.emplace_back(
        Circle{.centre = {static_cast<double>(i), 0.0}, .radius = kStateRadius, .fill = fill});
  }
  scene.shapes.emplace_back(Circle{.centre = {static_cast<double>(index_), 0.0},
                                   .radius = kAgentRadius,
                                   .fill = envs_detail::kAgentBlue});
  return scene;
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

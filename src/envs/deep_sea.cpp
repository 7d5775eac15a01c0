#include "hdrl/envs/deep_sea.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "checks.hpp"
#include "factories.hpp"
#include "hdrl/error.hpp"
#include "hdrl/rng.hpp"
#include "option_reader.hpp"
#include "scene_shapes.hpp"

namespace hdrl {
namespace {

constexpr double kTreasure = 1.0;
// bsuite's unscaled move cost: moving right costs it / N, so that the N moves right of the
// optimal path cost it in all.
constexpr double kMoveCost = 0.01;

std::vector<int> draw_mapping(int n, std::uint64_t seed) {
  Pcg64 generator(seed);
  std::vector<int> right_action(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int& action : right_action) action = static_cast<int>(generator.integers(0, 2));
  return right_action;
}

bool is_index_in(double value, int low, int high) {
  return value >= low && value <= high && value == std::floor(value);
}

}  // namespace

DeepSea::DeepSea(int n) : n_(n) {
  if (n < 1) throw Error(fmt::format("a deep sea needs a grid at least 1 wide, got {}", n));
  right_action_ = draw_mapping(n, 0);
  const std::size_t cells = right_action_.size();
  observation_space_.low.assign(cells, 0.0F);
  observation_space_.high.assign(cells, 1.0F);
}

Observation DeepSea::reset(std::optional<std::uint64_t> seed) {
  if (seed) right_action_ = draw_mapping(n_, *seed);
  row_ = 0;
  column_ = 0;
  furthest_ = 0;
  return current_observation();
}

StepResult DeepSea::step(int action) {
  const std::string name = fmt::format("DeepSea-{}", n_);
  envs_detail::check_action(action_space_, action, name);
  if (row_ == n_) throw Error(fmt::format("{}: step after the episode terminated", name));
  const bool right = action == right_action(row_, column_);
  const bool treasure = right && column_ == n_ - 1;
  // bsuite's order: the treasure first, then the move's cost.
  double reward = 0.0;
  if (treasure) reward += kTreasure;
  if (right) {
    reward -= kMoveCost / n_;
    column_ = std::min(column_ + 1, n_ - 1);
  } else {
    column_ = std::max(column_ - 1, 0);
  }
  ++row_;
  furthest_ = std::max(furthest_, column_);
  const StepInfo info{.goal_reached = treasure, .furthest_state = furthest_};
  return {current_observation(), reward, row_ == n_, false, info};
}

int DeepSea::right_action(int row, int column) const {
  if (row < 0 || row >= n_ || column < 0 || column >= n_) {
    throw Error(fmt::format("DeepSea-{} has no cell ({}, {})", n_, row, column));
  }
  return right_action_[static_cast<std::size_t>(row * n_ + column)];
}

Scene DeepSea::scene() const {
  // Cell (row, column) is the unit square at x = column, y = n - 1 - row; the row below the
  // grid, y in [-1, 0], is where the walk ends.
  constexpr double kGridLine = 0.03, kAgentInset = 0.15;
  constexpr Colour kReachable{200, 220, 240};
  const auto n = static_cast<double>(n_);
  Scene scene{.left = 0.0, .right = n, .bottom = -1.0, .top = n};
  // After r steps the column is at most r: the reachable cells form a staircase.
  Polygon reachable{.points = {{0.0, n}}, .fill = kReachable};
  for (int row = 0; row < n_; ++row) {
    reachable.points.push_back({row + 1.0, n - row});
    reachable.points.push_back({row + 1.0, n - row - 1.0});
  }
  reachable.points.push_back({0.0, 0.0});
  scene.shapes.emplace_back(std::move(reachable));
  scene.shapes.emplace_back(envs_detail::rectangle(n - 1.0, n, 0.0, 1.0, envs_detail::kFlagYellow));
  for (int i = 0; i <= n_; ++i) {
    const double at = i;
    scene.shapes.emplace_back(
        Polyline{.points = {{at, 0.0}, {at, n}}, .width = kGridLine, .colour = envs_detail::kGrey});
    scene.shapes.emplace_back(
        Polyline{.points = {{0.0, at}, {n, at}}, .width = kGridLine, .colour = envs_detail::kGrey});
  }
  const double cell_bottom = n - 1.0 - row_;
  scene.shapes.emplace_back(envs_detail::rectangle(
      column_ + kAgentInset, column_ + 1.0 - kAgentInset, cell_bottom + kAgentInset,
      cell_bottom + 1.0 - kAgentInset, envs_detail::kAgentBlue));
  return scene;
}

std::vector<double> DeepSea::state() const {
  return {static_cast<double>(row_), static_cast<double>(column_)};
}

void DeepSea::set_state(std::span<const double> state) {
  const std::string name = fmt::format("DeepSea-{}", n_);
  envs_detail::check_state_size(state, 2, name);
  const double row = state[0];
  const double column = state[1];
  if (!is_index_in(row, 0, n_ - 1) || !is_index_in(column, 0, static_cast<int>(row))) {
    throw Error(fmt::format(
        "{}'s state is a row in 0..{} and a column in 0..row, the cells a walk from the top-left "
        "reaches; got ({}, {})",
        name, n_ - 1, row, column));
  }
  row_ = static_cast<int>(row);
  column_ = static_cast<int>(column);
  furthest_ = column_;
}

Observation DeepSea::current_observation() const {
  Observation one_hot(observation_space_.size(), 0.0F);
  if (row_ < n_) one_hot[static_cast<std::size_t>(row_ * n_ + column_)] = 1.0F;
  return one_hot;
}

std::unique_ptr<Env> envs_detail::make_deep_sea(const std::string& name, int n,
                                                const EnvOptions& options) {
  OptionReader(name, options).finish();
  return std::make_unique<DeepSea>(n);
}

}  // namespace hdrl

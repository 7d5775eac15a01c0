#pragma once

// bsuite's deep sea (Osband et al. 2020, the Behaviour Suite), deterministic, with its
// per-cell action mapping: an N x N grid, starting in the top-left cell. Every step goes one row
// down and one column left or right (the column clipped to the grid); after N steps the episode
// terminates. Which of the actions 0 and 1 means "right" is drawn per cell. Moving right costs
// 0.01 / N; moving right from the bottom-right cell, the last step of the one path that gets
// there, also pays 1. The optimal return is therefore 1 - 0.01 = 0.99 and every other policy
// earns at most 0, while a random one finds the treasure with probability 2^-N: the task needs
// deep exploration.

#include <cstdint>
#include <optional>
#include <vector>

#include "hdrl/env.hpp"

namespace hdrl {

class DeepSea final : public Env, public StateRestorable, public Drawable {
 public:
  // Throws hdrl::Error for n < 1. The action mapping is seed 0's until a reset draws another.
  explicit DeepSea(int n);

  int size() const { return n_; }

  // A seed draws a new action mapping, one fair coin per cell; a reset without a seed keeps the
  // mapping, so that a run seeded once (as the training loop seeds it) sees one fixed sea, as
  // bsuite's environment draws its mapping once, when it is made.
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  // Its info: goal_reached on the step that collects the treasure, and in furthest_state the
  // furthest column (0-based) the episode has reached. Throws hdrl::Error after the episode
  // has terminated, until the next reset.
  StepResult step(int action) override;

  const BoxSpace& observation_space() const override { return observation_space_; }
  const DiscreteSpace& action_space() const override { return action_space_; }

  // The action that moves right in the cell (row, column), each 0-based; throws hdrl::Error for
  // a cell outside the grid.
  int right_action(int row, int column) const;

  // {row, column}, 0-based; row N once the episode has terminated.
  std::vector<double> state() const override;
  // One-hot of size N * N, row-major: 1 at row * N + column. All zeros once the episode has
  // terminated, as bsuite's observation beyond the last row.
  Observation current_observation() const override;
  StateRestorable* restorable() override { return this; }
  // Accepts a cell the walk can reach: row in 0..N-1, column in 0..row. Keeps the mapping.
  void set_state(std::span<const double> state) override;
  // The grid, row 0 at the top, with the cells the walk can reach shaded, the treasure's cell
  // and the agent's; once the episode has terminated, the agent below the grid.
  const Drawable* drawable() const override { return this; }
  Scene scene() const override;
  double frames_per_second() const override { return 4.0; }

 private:
  int n_;
  int row_ = 0;
  int column_ = 0;
  int furthest_ = 0;               // since the reset, or since the state was set
  std::vector<int> right_action_;  // per cell, row-major
  BoxSpace observation_space_;
  DiscreteSpace action_space_{2};
};

}  // namespace hdrl

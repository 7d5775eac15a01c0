// A user's own environment, trained on with hdrl's BQHD: a corridor of kCells cells, entered at
// the left end. Each step moves one cell left or right and costs 1, until the right end ends the
// episode; an episode is cut off after kStepLimit steps. The best return is -(kCells - 1).
// Prints the learning curve and, last, the mean return of the final 20 episodes.

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/env.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/train_loop.hpp"

namespace {

constexpr int kCells = 8;
constexpr int kStepLimit = 30;

class Corridor final : public hdrl::Env {
 public:
  hdrl::Observation reset(std::optional<std::uint64_t> /*seed*/) override {
    cell_ = 0;
    steps_ = 0;
    return current_observation();
  }

  hdrl::StepResult step(int action) override {
    if (!actions_.contains(action)) throw std::invalid_argument("the corridor has actions 0 and 1");
    cell_ = std::clamp(cell_ + (action == 1 ? 1 : -1), 0, kCells - 1);
    ++steps_;
    const bool at_end = cell_ == kCells - 1;
    return {current_observation(), -1.0, at_end, !at_end && steps_ == kStepLimit};
  }

  const hdrl::BoxSpace& observation_space() const override { return observations_; }
  const hdrl::DiscreteSpace& action_space() const override { return actions_; }
  std::vector<double> state() const override { return {static_cast<double>(cell_)}; }
  // The cell's position along the corridor, from 0 at the entrance to 1 at the end.
  hdrl::Observation current_observation() const override {
    return {static_cast<float>(cell_) / (kCells - 1)};
  }

 private:
  int cell_ = 0;
  int steps_ = 0;
  hdrl::BoxSpace observations_{{0.0F}, {1.0F}};
  hdrl::DiscreteSpace actions_{2};
};

}  // namespace

int main() {
  constexpr std::uint64_t kSeed = 0;
  Corridor corridor;
  hdrl::Config config = hdrl::preset_for("bqhd");
  config.dim = 500;
  // Cells 1/7 apart: neighbours' encodings are exp(-(3/7)^2 / 2) = 0.91 alike, so what is learnt
  // in one cell carries to the next.
  config.obs_scale = {3.0};
  hdrl::HdcAgent agent(config, 1, corridor.action_space().n, kSeed);

  hdrl::MovingAverage average(hdrl::kAverageWindow);
  hdrl::run_training(corridor, agent, {.episodes = 200}, kSeed, [&](const hdrl::EpisodeRecord& e) {
    average.add(e.episode_return);
    if (e.episode % 20 == 0) {
      std::printf("episode %lld  length %lld  %zu-episode average return %.2f\n", e.episode,
                  e.length, hdrl::kAverageWindow, average.mean());
    }
  });
  std::printf("final %zu-episode average return: %.2f\n", hdrl::kAverageWindow, average.mean());
  return 0;
}

#pragma once

// A whole HDC agent step as `hdrl train` runs it, on random states: act on a state, store the
// transition, and train when an update is due (sample, encode 2B states, Eq. 4 on every
// sub-model). The benchmarks that time whole steps share it, so that they time the same thing.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <span>

#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/hdc/types.hpp"

namespace hdrl::bench {

// The agent steps through the rows of `states` in turn, each one's next state the row after it.
class AgentSteps {
 public:
  AgentSteps(HdcAgent& agent, const RowMatrix& states, int actions)
      : agent_(agent), states_(states), actions_(actions) {
    agent_.on_episode_start();
  }

  // Untimed transitions, so that the timed steps find the replay buffer as full as wanted.
  void store(int transitions) {
    for (int t = 0; t < transitions; ++t) {
      agent_.observe({row(t), t % actions_, 1.0, row(t + 1), false, false});
    }
  }

  // One act-and-observe per iteration of the benchmark.
  void time(benchmark::State& state) {
    int t = 0;
    for (auto _ : state) {
      const int action = agent_.act(row(t));
      agent_.observe({row(t), action, 1.0, row(t + 1), false, false});
      ++t;
    }
  }

 private:
  std::span<const float> row(int t) const {
    return {states_.row(t % states_.rows()).data(), static_cast<std::size_t>(states_.cols())};
  }

  HdcAgent& agent_;
  const RowMatrix& states_;
  int actions_;
};

}  // namespace hdrl::bench

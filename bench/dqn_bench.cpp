// Throughput of the DQN baselines on LibTorch (one thread, as every algorithm is measured):
// one training update of DDQN (k = 1) and of BDQN's k = 10 separate networks n -> 128 -> 256 -> m,
// n = 4 observations, m = 2 actions (CartPole), at minibatch B = 32 (the HDC agents' and the
// Python reference's) and B = 64 (the DQN preset's); and a whole agent step as `hdrl train` runs
// it.

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/dqn/dqn_agent.hpp"

namespace hdrl {
namespace {

constexpr int kObservationSize = 4;
constexpr int kActions = 2;
constexpr int kStates = 256;

std::vector<float> random_states() {
  Pcg64 rng(1);
  std::vector<float> states(kStates * kObservationSize);
  for (auto& x : states) x = static_cast<float>(rng.uniform(-1, 1));
  return states;
}

std::span<const float> state_row(const std::vector<float>& states, int t) {
  return std::span<const float>(states).subspan(
      static_cast<std::size_t>(t % kStates) * kObservationSize, kObservationSize);
}

// The BDQN preset (greedy, p = 1) with k networks and minibatch B, its buffer holding B
// transitions. With k = 1 it trains exactly as DDQN does (the two differ in epsilon alone).
std::unique_ptr<DqnAgent> filled_agent(int members, int batch, const std::vector<float>& states) {
  Config config = preset_for("bdqn");
  config.ensemble_size = members;
  config.batch_size = batch;
  auto agent = std::make_unique<DqnAgent>(config, kObservationSize, kActions, 0);
  agent->on_episode_start();
  for (int t = 0; t < batch; ++t) {
    agent->observe(
        {state_row(states, t), t % kActions, 1.0, state_row(states, t + 1), false, false});
  }
  return agent;
}

// Args: k, B. Each iteration stores one transition and makes one update: sample B, the
// Double-DQN target of all k networks, the masked Huber loss, backward, one Adam step.
void BM_TrainingUpdate(benchmark::State& state) {
  const auto members = static_cast<int>(state.range(0));
  const auto batch = static_cast<int>(state.range(1));
  const std::vector<float> states = random_states();
  const auto agent = filled_agent(members, batch, states);
  int t = 0;
  for (auto _ : state) {
    agent->observe(
        {state_row(states, t), t % kActions, 1.0, state_row(states, t + 1), false, false});
    ++t;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(members == 1 ? "ddqn" : "bdqn");
}
BENCHMARK(BM_TrainingUpdate)
    ->Args({1, 32})
    ->Args({1, 64})
    ->Args({10, 32})
    ->Args({10, 64})
    ->Unit(benchmark::kMicrosecond);

// Args: k. One greedy action of the acting network on one observation.
void BM_Act(benchmark::State& state) {
  const std::vector<float> states = random_states();
  const auto agent = filled_agent(static_cast<int>(state.range(0)), 32, states);
  int t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(agent->act(state_row(states, t++)));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Act)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hdrl

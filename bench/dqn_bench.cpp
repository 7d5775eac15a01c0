// Throughput of the DQN baselines on LibTorch (one thread, as every algorithm is measured):
// one training update of DDQN (k = 1) and of BDQN's k = 10 separate networks n -> 128 -> 256 -> m,
// n = 4 observations, m = 2 actions (CartPole), at minibatch B = 32 (the HDC agents' and the
// Python reference's) and B = 64 (the DQN preset's); BDQN's update on DeepSea's one-hot rows,
// gathered and as a dense product; and one greedy action.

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

// Rows of n entries, row t's entry (t * 7919 mod n) being 1, as DeepSea's cells are; row 0 also has
// entry 1 set where `first_row_dense`.
std::vector<float> one_hot_row(int n, int t, bool first_row_dense) {
  std::vector<float> row(static_cast<std::size_t>(n), 0.0F);
  row[static_cast<std::size_t>((7919LL * t) % n)] = 1.0F;
  if (first_row_dense && t == 0) row[1] = 1.0F;
  return row;
}

// Args: n, gathered. One BDQN update (k = 10, B = 64, the preset's networks) on DeepSea-N's rows
// of n = N * N entries with one 1 in each. With gathered = 0 the buffer's first row has a second 1,
// which turns its store dense, so that the same one-hot rows go through the dense first layer:
// side by side, the two show what gathering them saves.
void BM_TrainingUpdateOnOneHotRows(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  const bool first_row_dense = state.range(1) == 0;
  constexpr int kBatch = 64;
  Config config = preset_for("bdqn");
  config.batch_size = kBatch;
  DqnAgent agent(config, n, kActions, 0);
  agent.on_episode_start();
  const auto observe = [&](int t) {
    const std::vector<float> row = one_hot_row(n, t, first_row_dense);
    const std::vector<float> next_row = one_hot_row(n, t + 1, false);
    agent.observe({row, t % kActions, 0.0, next_row, false, false});
  };
  for (int t = 0; t < kBatch; ++t) observe(t);
  int t = kBatch;
  for (auto _ : state) observe(t++);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(first_row_dense ? "dense product" : "gathered");
}
BENCHMARK(BM_TrainingUpdateOnOneHotRows)
    ->ArgsProduct({{400, 2500}, {0, 1}})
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

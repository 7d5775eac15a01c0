// Throughput of the HDC kernels at the paper's sizes: BQHD (D = 2000, k = 10) and QHD
// (D = 6000, k = 1), m = 2 actions, n = 4 observations (CartPole), minibatch B = 32.
// The GEMM benchmarks give the machine's single-core matrix-product throughput on the same
// shapes, the limit the training update is measured against.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "agent_steps.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/hdc/phasor_encoder.hpp"
#include "hdrl/hdc/stacked_ensemble.hpp"

namespace hdrl {
namespace {

constexpr int kObservationSize = 4;
constexpr int kActions = 2;
constexpr int kBatch = 32;

RowMatrix random_states(int rows) {
  Pcg64 rng(1);
  RowMatrix states(rows, kObservationSize);
  for (int r = 0; r < rows; ++r) {
    for (int j = 0; j < kObservationSize; ++j)
      states(r, j) = static_cast<float>(rng.uniform(-1, 1));
  }
  return states;
}

void set_flops(benchmark::State& state, double flops_per_iteration) {
  state.counters["FLOP/s"] = benchmark::Counter(
      flops_per_iteration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void time_encoding(benchmark::State& state, const PhasorEncoder& encoder, const RowMatrix& states) {
  RowMatrix features;
  for (auto _ : state) {
    encoder.encode(states, features);
    benchmark::DoNotOptimize(features.data());
  }
  state.SetItemsProcessed(state.iterations() * states.rows());
}

// Args: dim, rows encoded at once (1 to act, 2B to train).
void BM_Encode(benchmark::State& state) {
  const auto dim = static_cast<int>(state.range(0));
  const auto rows = static_cast<int>(state.range(1));
  Pcg64 rng(0);
  const PhasorEncoder encoder(kObservationSize, dim, true, {}, rng);
  time_encoding(state, encoder, random_states(rows));
}
BENCHMARK(BM_Encode)
    ->Args({2000, 1})
    ->Args({2000, 2 * kBatch})
    ->Args({6000, 1})
    ->Args({6000, 2 * kBatch});

// DeepSea-50's observation, a one-hot of 2500 cells, against a dense observation of the same size.
// Args: dim, rows, one-hot (1) or dense (0).
void BM_EncodeDeepSea50(benchmark::State& state) {
  constexpr int kCells = 50 * 50;
  const auto dim = static_cast<int>(state.range(0));
  const auto rows = static_cast<int>(state.range(1));
  Pcg64 rng(0);
  const PhasorEncoder encoder(kCells, dim, true, {}, rng);
  RowMatrix states = RowMatrix::Constant(rows, kCells, 0.5F);
  states.col(0).setConstant(0.25F);  // not a thermometer, which the encoder sums otherwise
  if (state.range(2) == 1) {
    states.setZero();
    for (int r = 0; r < rows; ++r) states(r, (97 * r) % kCells) = 1.0F;
  }
  time_encoding(state, encoder, states);
}
BENCHMARK(BM_EncodeDeepSea50)
    ->ArgNames({"dim", "rows", "one_hot"})
    ->Args({2000, 1, 1})
    ->Args({2000, 1, 0})
    ->Args({2000, 2 * kBatch, 1})
    ->Args({2000, 2 * kBatch, 0});

// Chain-100's observation, a thermometer: a minibatch of states all `depth` percent of the way
// along the chain. Beside it the same rows with their first entry halved, no longer a thermometer,
// which take the blocked product of every entry. Args: depth, thermometer (1) or not (0).
void BM_EncodeChain100(benchmark::State& state) {
  constexpr int kStates = 100;
  Pcg64 rng(0);
  const PhasorEncoder encoder(kStates, 2000, true, {}, rng);
  RowMatrix states = RowMatrix::Zero(2 * kBatch, kStates);
  states.leftCols(std::max<Eigen::Index>(2, state.range(0) * kStates / 100)).setOnes();
  if (state.range(1) == 0) states.col(0).setConstant(0.5F);
  time_encoding(state, encoder, states);
}
BENCHMARK(BM_EncodeChain100)
    ->ArgNames({"depth_percent", "thermometer"})
    ->ArgsProduct({{10, 50, 100}, {1, 0}});

// Args: dim, members.
void BM_QValuesOfAMinibatch(benchmark::State& state) {
  const auto dim = static_cast<int>(state.range(0));
  const auto members = static_cast<int>(state.range(1));
  Pcg64 rng(0);
  const PhasorEncoder encoder(kObservationSize, dim, true, {}, rng);
  const StackedEnsemble ensemble(members, kActions, dim, ModelInit::normal, 5.0, rng);
  RowMatrix features;
  encoder.encode(random_states(kBatch), features);
  RowMatrix q;
  for (auto _ : state) {
    ensemble.q_values(features, q);
    benchmark::DoNotOptimize(q.data());
  }
  set_flops(state, 2.0 * kBatch * 2 * dim * members * kActions);
}
BENCHMARK(BM_QValuesOfAMinibatch)->Args({2000, 10})->Args({6000, 1});

// One training update on an encoded minibatch: online Q, target Q, TD errors, masked update.
void BM_TdUpdate(benchmark::State& state) {
  const auto dim = static_cast<int>(state.range(0));
  const auto members = static_cast<int>(state.range(1));
  Pcg64 rng(0);
  const PhasorEncoder encoder(kObservationSize, dim, true, {}, rng);
  StackedEnsemble ensemble(members, kActions, dim, ModelInit::normal, 5.0, rng);
  RowMatrix features;
  RowMatrix next_features;
  encoder.encode(random_states(kBatch), features);
  encoder.encode(random_states(kBatch) * 0.5F, next_features);
  std::vector<int> actions(kBatch);
  // Grouped by action, as ReplayBuffer::sample hands them over.
  for (int b = 0; b < kBatch; ++b) actions[static_cast<std::size_t>(b)] = b * kActions / kBatch;
  const std::vector<float> rewards(kBatch, 1.0F);
  const std::vector<float> discounts(kBatch, 0.99F);
  const EncodedBatch batch{features, next_features, actions, rewards, discounts, nullptr};
  for (auto _ : state) {
    ensemble.td_update(batch, 1e-6F);
    benchmark::DoNotOptimize(ensemble.weights().data());
  }
  // Online Q and the update touch only the taken action's rows; the target needs all m.
  set_flops(state, (2.0 + kActions) * kBatch * 2 * dim * members * 2);
}
BENCHMARK(BM_TdUpdate)->Args({2000, 10})->Args({6000, 1});

// A whole agent step as `hdrl train` runs it (agent_steps.hpp).
void BM_AgentStep(benchmark::State& state) {
  Config config = preset_for(state.range(0) == 0 ? "bqhd" : "qhd");
  HdcAgent agent(config, kObservationSize, kActions, 0);
  const RowMatrix states = random_states(256);
  bench::AgentSteps steps(agent, states, kActions);
  steps.store(kBatch);
  steps.time(state);
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(state.range(0) == 0 ? "bqhd D=2000 k=10" : "qhd D=6000 k=1");
}
BENCHMARK(BM_AgentStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The machine's single-core float GEMM throughput: the training update's shape
// (B x 2D times 2D x km) and a large square product for the peak.
void BM_Gemm(benchmark::State& state) {
  const auto rows = state.range(0);
  const auto inner = state.range(1);
  const auto cols = state.range(2);
  const RowMatrix a = RowMatrix::Random(rows, inner);
  const RowMatrix b = RowMatrix::Random(cols, inner);
  RowMatrix c(rows, cols);
  for (auto _ : state) {
    c.noalias() = a * b.transpose();
    benchmark::DoNotOptimize(c.data());
  }
  set_flops(state, 2.0 * static_cast<double>(rows * inner * cols));
}
BENCHMARK(BM_Gemm)->Args({kBatch, 4000, 20})->Args({kBatch, 12000, 2})->Args({512, 512, 512});

}  // namespace
}  // namespace hdrl

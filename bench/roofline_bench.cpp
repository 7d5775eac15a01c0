// An HDC training step against the machine's limit, a roofline. For a shape (the algorithm,
// D, k, m actions, n observations, minibatch B; one update per environment step) it prints
// the work of each part of the step (multiply-adds, sin and cos values, bytes touched), the
// speed this machine reaches on exactly that work (the kernels' single-core matrix product on
// the part's shape, their vectorised sin/cos, or both in the one pass of an encoder that fuses
// them, the bandwidth of a copy as large as the data the part touches), and the time a step
// cannot beat at those speeds: each part takes the longer of its arithmetic and its memory
// traffic. The benchmark then times the whole step as `hdrl train` runs it; its counter
// of_bound is the bound over the measured time.
//
//   roofline_bench [--shape=ALGO,D,k,m,n,B[,R] ...] [Google Benchmark flags]
//
// R, where given, is the replay buffer's capacity, filled before the step is timed (otherwise
// the buffer holds the first B transitions); scripts/cost_curves.py sweeps every size.
//
// Without --shape: BQHD at the paper's sizes (W32: D 2000, k 10, B 32), QHD (D 6000, k 1) and
// BQHD in the online setting of a small device (B 1). What the bound leaves out (sampling the
// replay buffer, the masks, the TD errors, the greedy choice) is what the step spends above it.

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "agent_steps.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/hdc/kernels.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {
namespace {

struct StepShape {
  std::string algo;
  int dim, members, actions, observation_size, batch;
  int replay = 0;  // > 0: the replay buffer's capacity, filled before the step is timed
};

StepShape parse_step_shape(const std::string& text) {
  StepShape s;
  char algo[16] = {};
  const int fields = std::sscanf(text.c_str(), "%15[a-z],%d,%d,%d,%d,%d,%d", algo, &s.dim,
                                 &s.members, &s.actions, &s.observation_size, &s.batch, &s.replay);
  if (fields < 6 || s.dim < 1 || s.members < 1 || s.actions < 1 || s.observation_size < 1 ||
      s.batch < 1 || (fields == 7 && s.replay < s.batch)) {
    fmt::print(stderr,
               "--shape wants ALGO,D,k,m,n,B[,R] with positive sizes and R >= B, got '{}'\n", text);
    std::exit(2);
  }
  s.algo = algo;
  if (s.algo != "qhd" && s.algo != "tqhd" && s.algo != "bqhd") {
    fmt::print(stderr, "--shape's algorithm must be qhd, tqhd or bqhd, got '{}'\n", s.algo);
    std::exit(2);
  }
  return s;
}

// The fastest of 5 samples of at least 50 ms each, in seconds per call of `work`: a peak is
// the best the machine reaches, and on a shared machine the slower samples are its neighbours.
template <typename Work>
double seconds_per_call(Work&& work) {
  std::vector<double> samples;
  for (int sample = 0; sample < 5; ++sample) {
    long calls = 0;
    const auto start = std::chrono::steady_clock::now();
    std::chrono::duration<double> elapsed{};
    do {
      work();
      ++calls;
      elapsed = std::chrono::steady_clock::now() - start;
    } while (elapsed.count() < 0.05);
    samples.push_back(elapsed.count() / static_cast<double>(calls));
  }
  return *std::min_element(samples.begin(), samples.end());
}

RowMatrix random_matrix(Eigen::Index rows, Eigen::Index cols) {
  Pcg64 rng(7);
  RowMatrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  return m;
}

using ProductKernel = void (*)(MatrixView, ConstMatrixView, ConstMatrixView);

// Multiply-adds per second of one of the kernels' products, out (rows x cols) = or += a (rows x
// inner) times b (inner x cols; given as its transpose to assign_product_transposed).
double product_rate(ProductKernel KernelPath::*product, Eigen::Index rows, Eigen::Index inner,
                    Eigen::Index cols) {
  const bool transposed = product == &KernelPath::assign_product_transposed;
  const RowMatrix a = random_matrix(rows, inner);
  const RowMatrix b = transposed ? random_matrix(cols, inner) : random_matrix(inner, cols);
  RowMatrix out = RowMatrix::Zero(rows, cols);
  const double seconds = seconds_per_call([&] {
    (kernels().*product)(writable_view_of(out), view_of(a), view_of(b));
    benchmark::DoNotOptimize(out.data());
  });
  return static_cast<double>(rows * inner * cols) / seconds;
}

// sin and cos values per second, the phasor features of `rows` x D phases.
double sincos_rate(Eigen::Index rows, Eigen::Index dim) {
  const RowMatrix phases = random_matrix(rows, dim) * 3.0F;
  const Eigen::VectorXf bias = Eigen::VectorXf::Zero(dim);
  RowMatrix features(rows, 2 * dim);
  const double seconds = seconds_per_call([&] {
    kernels().phasor_features(view_of(phases), bias.data(), writable_view_of(features));
    benchmark::DoNotOptimize(features.data());
  });
  return static_cast<double>(2 * rows * dim) / seconds;
}

// sin and cos values per second of the features of `rows` states of n entries where the encoder
// fuses its product with the phasors (fuses_product, hdrl/hdc/kernels.hpp): there the product's
// multiply-adds are done beside the sin and cos, in one pass, and are timed with them.
double fused_encoding_rate(Eigen::Index rows, Eigen::Index inputs, Eigen::Index dim) {
  const RowMatrix states = random_matrix(rows, inputs);
  const RowMatrix theta = random_matrix(inputs, dim);
  const Eigen::VectorXf bias = Eigen::VectorXf::Zero(dim);
  RowMatrix features(rows, 2 * dim);
  const double seconds = seconds_per_call([&] {
    kernels().phasor_features_of_product(view_of(states), view_of(theta), bias.data(),
                                         writable_view_of(features));
    benchmark::DoNotOptimize(features.data());
  });
  return static_cast<double>(2 * rows * dim) / seconds;
}

// Bytes per second read and written by a copy of `bytes` / 2 bytes: the bandwidth of the level
// of the memory hierarchy that data of that size lives in.
double bandwidth(double bytes) {
  const auto floats = std::max<Eigen::Index>(1024, static_cast<Eigen::Index>(bytes / 8));
  const Eigen::ArrayXf from = Eigen::ArrayXf::Random(floats);
  Eigen::ArrayXf to(floats);
  const double seconds = seconds_per_call([&] {
    to = from;
    benchmark::DoNotOptimize(to.data());
  });
  return static_cast<double>(2 * 4 * floats) / seconds;
}

struct Part {
  std::string name;
  double multiply_adds;
  double sincos;
  double bytes;
  double macs_per_second;  // on this part's shape; 0 where they are timed with the sin and cos
  double sincos_per_second;
  double bytes_per_second;
  double bound_seconds() const {
    const double arithmetic = (macs_per_second > 0 ? multiply_adds / macs_per_second : 0) +
                              (sincos > 0 ? sincos / sincos_per_second : 0);
    return std::max(arithmetic, bytes / bytes_per_second);
  }
};

// The parts of one step of Eq. 4 training: act on one state, then one update on B transitions
// (s and s' encoded together). A (sub-model, action) row of the model is 2D floats.
std::vector<Part> parts_of_a_step(const StepShape& s) {
  const double d = s.dim, k = s.members, m = s.actions, n = s.observation_size, b = s.batch;
  const double row = 2 * d, model = k * m * row, f = sizeof(float);
  // The online estimate and the update touch the rows of the actions the minibatch took.
  const double taken_rows = k * std::min(m, b) * row;
  // Encoding `rows` states: the product and then the phasors, or both in one pass.
  const auto encoding = [&](std::string name, Eigen::Index rows) {
    const double r = static_cast<double>(rows);
    Part part{std::move(name), r * n * d, 2 * r * d, f * (n * d + r * 3 * d), 0, 0, 0};
    if (fuses_product(s.observation_size, s.dim)) {
      part.sincos_per_second = fused_encoding_rate(rows, s.observation_size, s.dim);
    } else {
      part.macs_per_second =
          product_rate(&KernelPath::assign_product, rows, s.observation_size, s.dim);
      part.sincos_per_second = sincos_rate(rows, s.dim);
    }
    return part;
  };
  std::vector<Part> parts = {
      encoding("encode s to act", 1),
      {"Q of the acting sub-model", m * row, 0, f * (m * row + row),
       product_rate(&KernelPath::assign_product_transposed, 1, 2 * s.dim, s.actions), 0, 0},
      encoding("encode s and s' of B", 2 * s.batch),
      {"online Q (taken actions)", b * k * row, 0, f * (taken_rows + b * row),
       product_rate(&KernelPath::assign_product_transposed, s.batch, 2 * s.dim, s.members), 0, 0},
      {"target Q (every action)", b * k * m * row, 0, f * (model + b * row),
       product_rate(&KernelPath::assign_product_transposed, s.batch, 2 * s.dim,
                    s.members * s.actions),
       0, 0},
      {"update (taken actions)", k * b * row, 0, f * (2 * taken_rows + b * row),
       product_rate(&KernelPath::add_product, s.members, s.batch, 2 * s.dim), 0, 0},
  };
  for (Part& part : parts) part.bytes_per_second = bandwidth(part.bytes);
  return parts;
}

double print_roofline(const StepShape& s, const std::vector<Part>& parts) {
  fmt::print("\n{} step, D {}, k {}, m {}, n {}, B {}, one update per step (kernels: {})\n\n",
             s.algo, s.dim, s.members, s.actions, s.observation_size, s.batch, kernels().name);
  fmt::print(
      "| part | multiply-adds | sin + cos | bytes | GMAC/s | Gvalues/s | GB/s | bound (us) |\n");
  fmt::print("| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  double total = 0;
  for (const Part& p : parts) {
    total += p.bound_seconds();
    fmt::print("| {} | {:.0f} | {:.0f} | {:.0f} | {} | {} | {:.1f} | {:.1f} |\n", p.name,
               p.multiply_adds, p.sincos, p.bytes,
               p.macs_per_second > 0 ? fmt::format("{:.1f}", p.macs_per_second / 1e9)
                                     : std::string("with sin + cos"),
               p.sincos > 0 ? fmt::format("{:.2f}", p.sincos_per_second / 1e9) : "-",
               p.bytes_per_second / 1e9, p.bound_seconds() * 1e6);
  }
  fmt::print("| the step's bound | | | | | | | {:.1f} |\n\n", total * 1e6);
  return total;
}

// The whole step as `hdrl train` runs it, on random states: act, store, one update.
void BM_StepAgainstItsBound(benchmark::State& state, const StepShape& s, double bound_seconds) {
  Config config = preset_for(s.algo);
  config.dim = s.dim;
  config.ensemble_size = s.members;
  config.batch_size = s.batch;
  config.train_every = 1;
  config.gradient_steps = 1;
  const int stored_before = s.replay > 0 ? s.replay : s.batch;
  if (s.replay > 0) {
    // A full buffer of R transitions, stored without training, that the timed steps keep full.
    config.replay_capacity = s.replay;
    config.learning_starts = s.replay;
  }
  HdcAgent agent(config, s.observation_size, s.actions, 0);
  const RowMatrix states = random_matrix(256, s.observation_size);
  bench::AgentSteps steps(agent, states, s.actions);
  steps.store(stored_before);
  const auto start = std::chrono::steady_clock::now();
  steps.time(state);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  state.counters["bound_us"] = bound_seconds * 1e6;
  state.counters["of_bound"] =
      bound_seconds / (elapsed.count() / static_cast<double>(state.iterations()));
}

}  // namespace
}  // namespace hdrl

int main(int argc, char** argv) {
  std::vector<hdrl::StepShape> shapes;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--shape=", 0) == 0) {
      shapes.push_back(hdrl::parse_step_shape(arg.substr(8)));
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (shapes.empty()) {
    shapes = {
        {"bqhd", 2000, 10, 2, 4, 32}, {"qhd", 6000, 1, 2, 4, 32}, {"bqhd", 2000, 10, 2, 4, 1}};
  }
  int rest_count = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_count, rest.data())) return 2;
  for (const hdrl::StepShape& s : shapes) {
    const double bound = hdrl::print_roofline(s, hdrl::parts_of_a_step(s));
    benchmark::RegisterBenchmark(
        fmt::format("BM_StepAgainstItsBound/{}/D:{}/k:{}/m:{}/n:{}/B:{}{}", s.algo, s.dim,
                    s.members, s.actions, s.observation_size, s.batch,
                    s.replay > 0 ? fmt::format("/R:{}", s.replay) : "")
            .c_str(),
        hdrl::BM_StepAgainstItsBound, s, bound)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}

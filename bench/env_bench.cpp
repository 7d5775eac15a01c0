// Environment steps per second, one core: LunarLander-v3 (Box2D) beside the classic-control
// environments. Each benchmark steps through whole episodes and resets when one ends, so the
// rate includes the resets a training run pays for.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <utility>

#include "hdrl/agents/lunar_lander_heuristic.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {
namespace {

// Uniformly random actions: short LunarLander episodes (it crashes), so resets weigh more.
void BM_RandomActionSteps(benchmark::State& state, const std::string& name) {
  const auto env = make_env(name);
  const int actions = env->action_space().n;
  Pcg64 rng(1);
  env->reset(0);
  for (auto _ : state) {
    const StepResult result = env->step(static_cast<int>(rng.integers(0, actions)));
    benchmark::DoNotOptimize(result.reward);
    if (result.terminated || result.truncated) env->reset();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_RandomActionSteps, LunarLander_v3, std::string("LunarLander-v3"));
BENCHMARK_CAPTURE(BM_RandomActionSteps, CartPole_v1, std::string("CartPole-v1"));
BENCHMARK_CAPTURE(BM_RandomActionSteps, Acrobot_v1, std::string("Acrobot-v1"));

// The heuristic's flights: long episodes that touch down and come to rest, as a trained agent's
// would.
void BM_HeuristicLunarLanderSteps(benchmark::State& state) {
  const auto env = make_env("LunarLander-v3");
  Observation observation = env->reset(0);
  for (auto _ : state) {
    StepResult result = env->step(lunar_lander_heuristic_action(observation));
    observation =
        result.terminated || result.truncated ? env->reset() : std::move(result.observation);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HeuristicLunarLanderSteps);

// A seeded reset alone: a fresh Box2D world and the hidden first step.
void BM_LunarLanderReset(benchmark::State& state) {
  const auto env = make_env("LunarLander-v3");
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(env->reset(seed++));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LunarLanderReset);

}  // namespace
}  // namespace hdrl

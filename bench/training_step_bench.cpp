// One environment step of training, for every algorithm, as `hdrl train` runs it: the agent
// acts, CartPole-long steps, the agent stores the transition and makes one minibatch update.
// The algorithms' presets and CartPole's task defaults; the run is measured once its replay
// buffer holds a minibatch. One process and one run, so that the ratios between algorithms
// (BQHD against BDQN, the paper's runtime claim) come from the same conditions.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/run/task_defaults.hpp"

namespace hdrl {
namespace {

constexpr const char* kEnv = "CartPole-long";

void BM_TrainingStep(benchmark::State& state, const std::string& algorithm) {
  std::unique_ptr<Env> env = make_env(kEnv);
  Config config = preset_for(algorithm);
  apply_task_defaults(config, kEnv, algorithm);
  std::unique_ptr<Agent> agent =
      make_agent(algorithm, config, static_cast<int>(env->observation_space().size()),
                 env->action_space().n, /*seed=*/0);
  Observation observation = env->reset(0);
  agent->on_episode_start();
  auto step = [&] {
    const int action = agent->act(observation);
    StepResult result = env->step(action);
    agent->observe({observation, action, result.reward, result.observation, result.terminated,
                    result.truncated});
    if (result.terminated || result.truncated) {
      agent->on_episode_end();
      observation = env->reset();
      agent->on_episode_start();
    } else {
      observation = std::move(result.observation);
    }
  };
  for (int t = 0; t < config.batch_size; ++t) step();  // until updates begin
  for (auto _ : state) step();
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(BM_TrainingStep, qhd, std::string("qhd"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TrainingStep, tqhd, std::string("tqhd"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TrainingStep, bqhd, std::string("bqhd"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TrainingStep, ddqn, std::string("ddqn"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TrainingStep, tdqn, std::string("tdqn"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_TrainingStep, bdqn, std::string("bdqn"))->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hdrl

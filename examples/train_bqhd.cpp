// Embedding hdrl: train BQHD on CartPole-v1 from C++ and print the learning curve.
// Build: part of the default build (target example_train_bqhd).

#include <cstdio>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/train_loop.hpp"

int main() {
  constexpr std::uint64_t kSeed = 0;
  auto env = hdrl::make_env("CartPole-v1");
  hdrl::Config config = hdrl::preset_for("bqhd");
  hdrl::apply_task_defaults(config, "CartPole-v1", "bqhd");
  config.dim = 1000;  // any key of the config table can be changed before the agent is built
  hdrl::HdcAgent agent(config, static_cast<int>(env->observation_space().size()),
                       env->action_space().n, kSeed);

  hdrl::MovingAverage average(hdrl::kAverageWindow);
  hdrl::run_training(*env, agent, {.episodes = 100}, kSeed, [&](const hdrl::EpisodeRecord& e) {
    average.add(e.episode_return);
    if (e.episode % 10 == 0) {
      std::printf("episode %lld  return %.0f  %zu-episode average %.1f\n", e.episode,
                  e.episode_return, hdrl::kAverageWindow, average.mean());
    }
  });
  return 0;
}

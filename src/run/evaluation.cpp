#include "hdrl/run/evaluation.hpp"

#include <fmt/format.h>

#include "hdrl/error.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {
namespace {

// Beside the agents' streams 1-3 (initialisation, acting, replay) of the same seed.
constexpr std::uint32_t kEvaluationStream = 4;

}  // namespace

std::vector<double> evaluate_greedily(Env& env, Agent& agent, int episodes,
                                      std::optional<std::uint64_t> seed) {
  if (episodes <= 0) throw Error(fmt::format("evaluation needs episodes, got {}", episodes));
  std::vector<double> returns;
  for (int episode = 0; episode < episodes; ++episode) {
    Observation observation = env.reset(episode == 0 ? seed : std::nullopt);
    double episode_return = 0.0;
    for (bool done = false; !done;) {
      StepResult result = env.step(agent.greedy_act(observation));
      episode_return += result.reward;
      done = result.terminated || result.truncated;
      observation = std::move(result.observation);
    }
    returns.push_back(episode_return);
  }
  return returns;
}

std::uint64_t evaluation_seed(std::uint64_t run_seed) {
  return Pcg64::for_stream(run_seed, kEvaluationStream).next_u64();
}

}  // namespace hdrl

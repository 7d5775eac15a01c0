#include "hdrl/run/train_loop.hpp"

#include <chrono>

#include "hdrl/error.hpp"

namespace hdrl {

RunTotals run_training(Env& env, Agent& agent, const RunLimits& limits, std::uint64_t seed,
                       const EpisodeCallback& on_episode) {
  if (!limits.episodes && !limits.steps) throw Error("a run needs an episode or a step limit");
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto seconds_since_start = [&] {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  auto reached = [](const std::optional<long long>& limit, long long count) {
    return limit && count >= *limit;
  };

  RunTotals totals;
  Observation observation = env.reset(seed);
  while (!reached(limits.episodes, totals.episodes) && !reached(limits.steps, totals.total_steps)) {
    agent.on_episode_start();
    EpisodeRecord record{.episode = totals.episodes + 1};
    bool done = false;
    while (!done && !reached(limits.steps, totals.total_steps)) {
      const int action = agent.act(observation);
      StepResult result = env.step(action);
      agent.observe({.observation = observation,
                     .action = action,
                     .reward = result.reward,
                     .next_observation = result.observation,
                     .terminated = result.terminated,
                     .truncated = result.truncated});
      record.episode_return += result.reward;
      ++record.length;
      ++totals.total_steps;
      record.furthest_state = result.info.furthest_state;
      done = result.terminated || result.truncated;
      observation = std::move(result.observation);
    }
    if (!done) break;  // cut off by the step limit
    agent.on_episode_end();
    ++totals.episodes;
    record.total_steps = totals.total_steps;
    record.wall_seconds = seconds_since_start();
    if (on_episode) on_episode(record);
    if (limits.stop_when && limits.stop_when(record)) break;
    observation = env.reset();
  }
  totals.wall_seconds = seconds_since_start();
  return totals;
}

}  // namespace hdrl

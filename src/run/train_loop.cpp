#include "hdrl/run/train_loop.hpp"

#include <chrono>

#include "hdrl/error.hpp"

namespace hdrl {

RunTotals run_training(Env& env, Agent& agent, const RunLimits& limits, std::uint64_t seed,
                       const EpisodeCallback& on_episode, const StepHook& every_steps) {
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
  auto call_hook_if_due = [&] {
    if (every_steps.every > 0 && totals.total_steps % every_steps.every == 0) {
      totals.wall_seconds = seconds_since_start();
      every_steps.call(totals);
    }
  };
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
      if (!done) call_hook_if_due();
    }
    if (!done) break;  // cut off by the step limit
    agent.on_episode_end();
    ++totals.episodes;
    record.total_steps = totals.total_steps;
    record.wall_seconds = seconds_since_start();
    if (on_episode) on_episode(record);
    call_hook_if_due();  // after the episode's end, so that the totals count it
    if (limits.stop_when && limits.stop_when(record)) break;
    observation = env.reset();
  }
  totals.wall_seconds = seconds_since_start();
  return totals;
}

}  // namespace hdrl

#include "hdrl/run/train_loop.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "hdrl/error.hpp"

namespace hdrl {

RunTotals run_training(Env& env, Agent& agent, const RunLimits& limits, std::uint64_t seed,
                       const EpisodeCallback& on_episode, const StepHook& every_steps,
                       const BetweenEpisodes& between) {
  if (!limits.episodes && !limits.steps) throw Error("a run needs an episode or a step limit");
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const double seconds_before = between.resumed_from ? between.resumed_from->wall_seconds : 0.0;
  auto seconds_since_start = [&] {
    return seconds_before + std::chrono::duration<double>(Clock::now() - start).count();
  };
  auto reached = [](const std::optional<long long>& limit, long long count) {
    return limit && count >= *limit;
  };

  RunTotals totals = between.resumed_from.value_or(RunTotals{});
  auto call_hook_if_due = [&] {
    if (every_steps.every > 0 && totals.total_steps % every_steps.every == 0) {
      totals.wall_seconds = seconds_since_start();
      every_steps.call(totals);
    }
  };
  Observation observation = between.resumed_from ? env.reset() : env.reset(seed);
  while (!reached(limits.episodes, totals.episodes) && !reached(limits.steps, totals.total_steps)) {
    agent.on_episode_start();
    EpisodeRecord record{.episode = totals.episodes + 1};
    bool done = false;
    while (!done && !reached(limits.steps, totals.total_steps)) {
      const int action = agent.act(observation);
      StepResult result = env.step(action);
      if (!std::isfinite(result.reward)) {
        throw Error(fmt::format("episode {}, step {}: the environment's reward is {}",
                                record.episode, record.length + 1, result.reward));
      }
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
    const bool at_a_limit =
        reached(limits.episodes, totals.episodes) || reached(limits.steps, totals.total_steps);
    if (between.go_on && !at_a_limit) {
      totals.wall_seconds = seconds_since_start();
      if (!between.go_on(totals)) break;
    }
    observation = env.reset();
  }
  totals.wall_seconds = seconds_since_start();
  return totals;
}

}  // namespace hdrl

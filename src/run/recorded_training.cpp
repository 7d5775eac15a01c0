#include "hdrl/run/recorded_training.hpp"

#include <fmt/format.h>

#include <cmath>

#include "hdrl/error.hpp"
#include "hdrl/run/moving_average.hpp"

namespace hdrl {
namespace {

// RunLimits' stop_when for the solve rule: true from the episode that meets it on, which it
// writes to `solved_episode`.
std::function<bool(const EpisodeRecord&)> stop_when_solved(
    const SolveRule& rule, std::optional<long long>& solved_episode) {
  if (!std::isfinite(rule.min_return) || rule.count <= 0) {
    throw Error(fmt::format(
        "a solve rule needs a finite return and a positive episode count, got {} and {}",
        rule.min_return, rule.count));
  }
  return [&solved_episode, rule, reached = 0LL](const EpisodeRecord& episode) mutable {
    if (episode.episode_return >= rule.min_return && ++reached == rule.count) {
      solved_episode = episode.episode;
    }
    return solved_episode.has_value();
  };
}

}  // namespace

TrainingOutcome train_and_record(Env& env, Agent& agent, const TrainingPlan& plan,
                                 std::uint64_t seed, RunRecorder& recorder,
                                 const TrainingProgress& progress) {
  TrainingOutcome outcome;
  RunLimits limits{.episodes = plan.episodes, .steps = plan.steps};
  if (plan.solve) limits.stop_when = stop_when_solved(*plan.solve, outcome.solved_episode);
  MovingAverage average(kAverageWindow);
  outcome.totals = run_training(env, agent, limits, seed, [&](const EpisodeRecord& episode) {
    recorder.record(episode);
    average.add(episode.episode_return);
    if (progress) progress(episode, average.mean());
  });
  if (!average.empty()) outcome.mean_return_last20 = average.mean();
  return outcome;
}

void add_outcome(nlohmann::json& summary, const TrainingPlan& plan,
                 const TrainingOutcome& outcome) {
  auto or_null = [](const auto& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
  };
  summary["mean_return_last20"] = or_null(outcome.mean_return_last20);
  if (plan.solve) {
    summary["solve_rule"] = {{"return", plan.solve->min_return}, {"count", plan.solve->count}};
    summary["solved_episode"] = or_null(outcome.solved_episode);
  }
}

}  // namespace hdrl

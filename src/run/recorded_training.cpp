#include "hdrl/run/recorded_training.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hdrl/error.hpp"
#include "hdrl/run/moving_average.hpp"

namespace hdrl {
namespace {

// RunLimits' stop_when for the solve rule: true from the episode that meets it on, which it
// writes to `solved_episode`; `reached` counts the episodes that met its return.
std::function<bool(const EpisodeRecord&)> stop_when_solved(
    const SolveRule& rule, long long& reached, std::optional<long long>& solved_episode) {
  if (!std::isfinite(rule.min_return) || rule.count <= 0) {
    throw Error(fmt::format(
        "a solve rule needs a finite return and a positive episode count, got {} and {}",
        rule.min_return, rule.count));
  }
  return [&reached, &solved_episode, rule](const EpisodeRecord& episode) {
    if (episode.episode_return >= rule.min_return && ++reached == rule.count) {
      solved_episode = episode.episode;
    }
    return solved_episode.has_value();
  };
}

// The StepHook that evaluates the agent on `env` and records each evaluation in `progress`.
StepHook evaluating_every(const EvaluationPlan& plan, Env* env, Agent& agent, std::uint64_t seed,
                          RunRecorder& recorder, RunState& progress) {
  if (plan.every_steps <= 0 || plan.episodes <= 0) {
    throw Error(
        fmt::format("an evaluation needs a positive period and episode count, got {} and {}",
                    plan.every_steps, plan.episodes));
  }
  if (env == nullptr) throw Error("an evaluation plan needs an environment of its own");
  return {.every = plan.every_steps,
          .call = [=, &agent, &recorder, &progress](const RunTotals& totals) {
            const bool first = progress.evaluations == 0;
            const std::vector<double> returns =
                evaluate_greedily(*env, agent, plan.episodes,
                                  first ? std::optional(evaluation_seed(seed)) : std::nullopt);
            const auto [low, high] = std::minmax_element(returns.begin(), returns.end());
            const EvaluationRecord record{
                .total_steps = totals.total_steps,
                .episodes = totals.episodes,
                .mean_return = std::accumulate(returns.begin(), returns.end(), 0.0) /
                               static_cast<double>(returns.size()),
                .min_return = *low,
                .max_return = *high};
            recorder.record(record);
            ++progress.evaluations;
            progress.last_evaluation = record;
            if (!progress.best_evaluation ||
                record.mean_return > progress.best_evaluation->mean_return) {
              progress.best_evaluation = record;
            }
          }};
}

}  // namespace

TrainingOutcome train_and_record(Env& env, Agent& agent, const TrainingPlan& plan,
                                 std::uint64_t seed, RunRecorder& recorder,
                                 const TrainingProgress& progress, Env* evaluation_env,
                                 const Checkpointing& checkpointing) {
  TrainingOutcome outcome;
  RunState& state = outcome.progress;
  state = checkpointing.resume_from.value_or(RunState{});
  RunLimits limits{.episodes = plan.episodes, .steps = plan.steps};
  if (plan.solve) {
    limits.stop_when = stop_when_solved(*plan.solve, state.solve_count, outcome.solved_episode);
  }
  const StepHook evaluation = plan.evaluation ? evaluating_every(*plan.evaluation, evaluation_env,
                                                                 agent, seed, recorder, state)
                                              : StepHook{};
  MovingAverage average(kAverageWindow, state.recent_returns);
  BetweenEpisodes between{.resumed_from = checkpointing.resume_from ? std::optional(state.totals)
                                                                    : std::nullopt};
  if (checkpointing.between_episodes) {
    between.go_on = [&](const RunTotals& totals) {
      state.totals = totals;
      state.recent_returns = average.values();
      return checkpointing.between_episodes(state);
    };
  }
  state.totals = run_training(
      env, agent, limits, seed,
      [&](const EpisodeRecord& episode) {
        recorder.record(episode);
        average.add(episode.episode_return);
        if (progress) progress(episode, average.mean());
      },
      evaluation, between);
  state.recent_returns = average.values();
  if (!average.empty()) outcome.mean_return_last20 = average.mean();
  return outcome;
}

void add_outcome(nlohmann::json& summary, const TrainingPlan& plan,
                 const TrainingOutcome& outcome) {
  auto or_null = [](const auto& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
  };
  summary["mean_return_last20"] = or_null(outcome.mean_return_last20);
  const RunState& progress = outcome.progress;
  if (plan.solve) {
    summary["solve_rule"] = {{"return", plan.solve->min_return}, {"count", plan.solve->count}};
    summary["solved_episode"] = or_null(outcome.solved_episode);
  }
  if (plan.evaluation) {
    auto fields = [](const std::optional<EvaluationRecord>& record) {
      if (!record) return nlohmann::json(nullptr);
      return nlohmann::json{{"total_steps", record->total_steps},
                            {"episodes", record->episodes},
                            {"mean_return", record->mean_return}};
    };
    summary["evaluation"] = {{"every_steps", plan.evaluation->every_steps},
                             {"episodes", plan.evaluation->episodes},
                             {"last", fields(progress.last_evaluation)},
                             {"best", fields(progress.best_evaluation)}};
  }
}

}  // namespace hdrl

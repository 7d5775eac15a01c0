#pragma once

// A training run as `hdrl train` records it: run_training with every finished episode written
// to the run's episodes.csv, the mean return of the last 20 episodes kept, and the run ended by
// the solve rule when it has one. What is left to the command is reading arguments and printing.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"
#include "hdrl/run/evaluation.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/run_recorder.hpp"
#include "hdrl/run/solve_rule.hpp"
#include "hdrl/run/train_loop.hpp"

namespace hdrl {

// The run ends at whichever comes first: the episode limit, the step limit, the solve rule.
struct TrainingPlan {
  std::optional<long long> episodes{};
  std::optional<long long> steps{};
  std::optional<SolveRule> solve{};
  std::optional<EvaluationPlan> evaluation{};  // greedy episodes every so many steps
};

struct TrainingOutcome {
  RunTotals totals{};
  std::optional<double> mean_return_last20{};  // none when no episode finished
  std::optional<long long> solved_episode{};   // the episode that met the solve rule, if one did
  std::optional<EvaluationRecord> last_evaluation{};
  std::optional<EvaluationRecord> best_evaluation{};  // the first of the highest mean return
};

// Called once each finished episode is recorded, with the mean return of the last 20 so far.
using TrainingProgress = std::function<void(const EpisodeRecord&, double mean_return_last20)>;

// Under plan.evaluation, evaluation_env (an environment of its own, like env) runs the greedy
// episodes, each evaluation recorded as it ends. Throws hdrl::Error for a solve rule whose
// return is not finite or whose count is not positive, for an evaluation plan that is not
// positive, or for one without an environment.
TrainingOutcome train_and_record(Env& env, Agent& agent, const TrainingPlan& plan,
                                 std::uint64_t seed, RunRecorder& recorder,
                                 const TrainingProgress& progress = nullptr,
                                 Env* evaluation_env = nullptr);

// The summary.json fields of an outcome beside run_summary()'s: mean_return_last20 and, under a
// solve rule, the rule and solved_episode (null when the rule was not met, as is that mean when
// no episode finished); under an evaluation plan, the plan and the last and best evaluations.
void add_outcome(nlohmann::json& summary, const TrainingPlan& plan, const TrainingOutcome& outcome);

}  // namespace hdrl

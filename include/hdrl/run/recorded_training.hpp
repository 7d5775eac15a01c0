#pragma once

// A training run as `hdrl train` records it: run_training with every finished episode written
// to the run's episodes.csv, the mean return of the last 20 episodes kept, and the run ended by
// the solve rule when it has one. What is left to the command is reading arguments and printing.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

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

// Where a run stands beyond what its agent and environments hold: what a checkpoint saves so that
// the run, resumed, records what it would have recorded had it never stopped.
struct RunState {
  RunTotals totals{};
  long long solve_count = 0;             // episodes so far that met the solve rule
  std::vector<double> recent_returns{};  // the last kAverageWindow returns, oldest first
  long long evaluations = 0;             // evaluations recorded
  std::optional<EvaluationRecord> last_evaluation{};
  std::optional<EvaluationRecord> best_evaluation{};  // the first of the highest mean return

  bool operator==(const RunState&) const = default;
};

struct TrainingOutcome {
  RunState progress{};
  std::optional<double> mean_return_last20{};  // none when no episode finished
  std::optional<long long> solved_episode{};   // the episode that met the solve rule, if one did
};

// A run that is saved as it goes and can continue where it was saved.
struct Checkpointing {
  // The progress of the run to continue; its agent and environments are restored already.
  std::optional<RunState> resume_from{};
  // Called between two episodes of a run that goes on, with its progress (e.g. to write a
  // checkpoint): false ends the run there.
  std::function<bool(const RunState&)> between_episodes{};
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
                                 Env* evaluation_env = nullptr,
                                 const Checkpointing& checkpointing = {});

// The summary.json fields of an outcome beside run_summary()'s: mean_return_last20 and, under a
// solve rule, the rule and solved_episode (null when the rule was not met, as is that mean when
// no episode finished); under an evaluation plan, the plan and the last and best evaluations.
void add_outcome(nlohmann::json& summary, const TrainingPlan& plan, const TrainingOutcome& outcome);

}  // namespace hdrl

// hdrl train: one training run, recorded as DIR/episodes.csv and DIR/summary.json.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "env_options.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/recorded_training.hpp"
#include "hdrl/run/run_recorder.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "progress_line.hpp"

namespace hdrl::cli {
namespace {

struct TrainArgs {
  std::string algo;
  std::string env;
  std::optional<long long> episodes;
  std::optional<long long> steps;
  std::uint64_t seed = 0;
  std::string out;
  std::string config_file;
  std::vector<std::string> sets;
  std::vector<std::string> env_opts;
  std::optional<double> solve_return;
  long long solve_count = 0;
  std::optional<long long> eval_every;
  int eval_episodes = 10;
  bool overwrite = false;
};

Config build_config(const TrainArgs& args) {
  Config config = preset_for(args.algo);
  apply_task_defaults(config, args.env, args.algo);
  if (!args.config_file.empty()) {
    apply_toml_file(config, args.config_file, {.selected = args.algo, .known = all_algorithms()});
  }
  for (const auto& assignment : args.sets) apply_assignment(config, assignment);
  validate(config);
  return config;
}

// Says which of the task's measured defaults this run starts from, so that a setting the user
// did not choose is never silent.
void report_task_defaults(const TrainArgs& args) {
  const std::vector<TaskDefault> applied = task_defaults_for(args.env, args.algo);
  if (applied.empty()) return;
  std::cout << fmt::format("{} defaults for {} (--config and --set override them):\n", args.env,
                           args.algo);
  for (const TaskDefault& entry : applied) {
    std::cout << fmt::format("  {}: {}\n", entry.assignment, entry.why);
  }
}

// The plan the arguments ask for, checked here so that a bad value is named by its flag.
TrainingPlan build_plan(const TrainArgs& args) {
  for (const auto& [name, value] :
       {std::pair{"--episodes", args.episodes}, {"--steps", args.steps},
        {"--eval-every", args.eval_every}}) {
    if (value && *value <= 0) throw Error(fmt::format("{} must be positive, got {}", name, *value));
  }
  TrainingPlan plan{.episodes = args.episodes, .steps = args.steps};
  if (args.eval_every) {
    if (args.eval_episodes <= 0) {
      throw Error(fmt::format("--eval-episodes must be positive, got {}", args.eval_episodes));
    }
    plan.evaluation = EvaluationPlan{.every_steps = *args.eval_every, .episodes = args.eval_episodes};
  }
  if (!args.solve_return) return plan;
  if (!std::isfinite(*args.solve_return)) throw Error("--solve-return must be a finite number");
  if (args.solve_count <= 0) {
    throw Error(fmt::format("--solve-count must be positive, got {}", args.solve_count));
  }
  plan.solve = SolveRule{.min_return = *args.solve_return, .count = args.solve_count};
  return plan;
}

void run(const TrainArgs& args) {
  const EnvOptions env_options = parse_env_options(args.env_opts);
  const TrainingPlan plan = build_plan(args);
  std::unique_ptr<Env> env = make_env(args.env, env_options);
  // Evaluation plays on an environment of its own, so that training's episodes stay as they are.
  std::unique_ptr<Env> evaluation_env = plan.evaluation ? make_env(args.env, env_options) : nullptr;
  const Config config = build_config(args);
  report_task_defaults(args);
  const auto observation_size = static_cast<int>(env->observation_space().size());
  const int action_count = env->action_space().n;
  std::unique_ptr<Agent> agent =
      make_agent(args.algo, config, observation_size, action_count, args.seed);

  RunRecorder recorder(args.out, args.overwrite);
  ProgressLine progress;
  const TrainingOutcome outcome = train_and_record(
      *env, *agent, plan, args.seed, recorder,
      [&](const EpisodeRecord& episode, double mean_return_last20) {
        progress.show(fmt::format(
            "{} {} | episode {} | return {:g} | avg{} {:.1f} | {:.0f} steps/s", args.algo, args.env,
            episode.episode, episode.episode_return, kAverageWindow, mean_return_last20,
            static_cast<double>(episode.total_steps) / std::max(episode.wall_seconds, 1e-9)));
      },
      evaluation_env.get());
  progress.finish();

  const RunTotals& totals = outcome.totals;
  nlohmann::json summary = run_summary("algo", args.algo, args.env, env_options, args.seed, totals);
  add_outcome(summary, plan, outcome);
  summary["config"] = to_json(config);
  recorder.write_summary(summary);
  std::cout << fmt::format(
      "{} on {} (seed {}): {} episodes, {} steps in {:.1f} s ({:.0f} steps/s); mean return of the "
      "last {} episodes {}\nwrote {}/episodes.csv and {}/summary.json\n",
      args.algo, args.env, args.seed, totals.episodes, totals.total_steps, totals.wall_seconds,
      totals.steps_per_second(), kAverageWindow,
      outcome.mean_return_last20 ? fmt::format("{:.2f}", *outcome.mean_return_last20)
                                 : std::string("n/a"),
      args.out, args.out);
  if (const auto& best = outcome.best_evaluation) {
    std::cout << fmt::format(
        "greedy evaluation ({} episodes every {} steps): last {:.2f}, best {:.2f} at step {}; "
        "wrote {}/evaluations.csv\n",
        plan.evaluation->episodes, plan.evaluation->every_steps,
        outcome.last_evaluation->mean_return, best->mean_return, best->total_steps, args.out);
  }
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand("train", "Train an agent on an environment and record the run");
  cmd->add_option("--algo", args->algo,
                  fmt::format("Algorithm: {}", fmt::join(all_algorithms(), ", ")))
      ->required();
  cmd->add_option("--env", args->env, "Environment name (see `hdrl envs`)")->required();
  auto* episodes = cmd->add_option("--episodes", args->episodes, "Stop after N finished episodes");
  auto* steps = cmd->add_option("--steps", args->steps, "Stop after N environment steps");
  episodes->excludes(steps);
  cmd->add_option("--seed", args->seed, "Seed of the environment and the agent")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory for episodes.csv and summary.json")
      ->required();
  cmd->add_option("--config", args->config_file,
                  "TOML file of config keys; a table [ALGO] holds keys for that algorithm alone "
                  "(configs/zoo/)");
  cmd->add_option("--set", args->sets, "Override one config key: key=value (repeatable)");
  cmd->add_option("--env-opt", args->env_opts, "Environment option: key=value (repeatable)");
  auto* solve_return = cmd->add_option(
      "--solve-return", args->solve_return,
      "Solve rule: stop once --solve-count episodes have returned at least this much");
  cmd->add_option("--solve-count", args->solve_count, "Solve rule: episodes needed")
      ->needs(solve_return);
  solve_return->needs(cmd->get_option("--solve-count"));
  auto* eval_every = cmd->add_option(
      "--eval-every", args->eval_every,
      "Every STEPS environment steps, evaluate the policy greedily (an ensemble by majority "
      "vote) on an environment of its own, into DIR/evaluations.csv; training is unchanged");
  cmd->add_option("--eval-episodes", args->eval_episodes, "Episodes of each evaluation")
      ->capture_default_str()
      ->needs(eval_every);
  cmd->add_flag("--overwrite", args->overwrite, "Replace a run already in --out");
  cmd->footer("Config keys (TOML files and --set use the same names):\n" + describe_keys());
  cmd->callback([args] {
    if (!args->episodes && !args->steps) throw Error("train needs --episodes N or --steps N");
    run(*args);
  });
}

}  // namespace hdrl::cli

// hdrl train: one training run, recorded as DIR/episodes.csv and DIR/summary.json, and saved as
// DIR/checkpoint.hdrl between episodes and at its end, from which `--resume DIR` continues it.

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
#include "hdrl/hdc/kernels.hpp"
#include "hdrl/run/recorded_training.hpp"
#include "hdrl/run/run_recorder.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/training_checkpoint.hpp"
#include "progress_line.hpp"
#include "stop_signals.hpp"
#include "train_run.hpp"

namespace hdrl::cli {
namespace {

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
  for (const auto& [name, value] : {std::pair{"--episodes", args.episodes},
                                    {"--steps", args.steps},
                                    {"--eval-every", args.eval_every},
                                    {"--checkpoint-every", args.checkpoint_every}}) {
    if (value && *value <= 0) throw Error(fmt::format("{} must be positive, got {}", name, *value));
  }
  TrainingPlan plan{.episodes = args.episodes, .steps = args.steps};
  if (args.eval_every) {
    if (args.eval_episodes <= 0) {
      throw Error(fmt::format("--eval-episodes must be positive, got {}", args.eval_episodes));
    }
    plan.evaluation =
        EvaluationPlan{.every_steps = *args.eval_every, .episodes = args.eval_episodes};
  }
  if (!args.solve_return) return plan;
  if (!std::isfinite(*args.solve_return)) throw Error("--solve-return must be a finite number");
  if (args.solve_count <= 0) {
    throw Error(fmt::format("--solve-count must be positive, got {}", args.solve_count));
  }
  plan.solve = SolveRule{.min_return = *args.solve_return, .count = args.solve_count};
  return plan;
}

// Where a run starts: from scratch, or where its checkpoint left it.
struct RunStart {
  EnvOptions env_options{};
  std::unique_ptr<Env> env{};
  std::unique_ptr<Agent> agent{};
  std::optional<TrainingCheckpoint> checkpoint{};  // a resumed run's
};

void train(const TrainArgs& args, const TrainingPlan& plan, const Config& config, RunStart start) {
  const EnvOptions& env_options = start.env_options;
  Env& env = *start.env;
  Agent& agent = *start.agent;
  // Evaluation plays on an environment of its own, so that training's episodes stay as they are.
  std::unique_ptr<Env> evaluation_env = plan.evaluation ? make_env(args.env, env_options) : nullptr;
  const std::filesystem::path checkpoint_path =
      std::filesystem::path(args.out) / kCheckpointFileName;
  Checkpointing checkpointing;
  std::optional<RunRecorder> recorder;
  if (start.checkpoint) {
    restore_environments(*start.checkpoint, args.seed, env, evaluation_env.get());
    checkpointing.resume_from = start.checkpoint->progress;
    recorder.emplace(RunRecorder::continuing(args.out, start.checkpoint->progress.totals.episodes,
                                             start.checkpoint->progress.evaluations));
  } else {
    recorder.emplace(args.out, args.overwrite);
  }
  const nlohmann::json description = describe_run(args, config);
  auto save = [&](bool finished, const RunState& progress) {
    save_training_checkpoint(checkpoint_path, description, finished, progress, agent, env,
                             evaluation_env.get());
  };
  StopSignals stop;
  checkpointing.between_episodes = [&](const RunState& progress) {
    if (stop.requested()) return false;
    if (args.checkpoint_every && progress.totals.episodes % *args.checkpoint_every == 0) {
      save(false, progress);
    }
    return true;
  };

  ProgressLine progress_line;
  const TrainingOutcome outcome = train_and_record(
      env, agent, plan, args.seed, *recorder,
      [&](const EpisodeRecord& episode, double mean_return_last20) {
        progress_line.show(fmt::format(
            "{} {} | episode {} | return {:g} | avg{} {:.1f} | {:.0f} steps/s", args.algo, args.env,
            episode.episode, episode.episode_return, kAverageWindow, mean_return_last20,
            static_cast<double>(episode.total_steps) / std::max(episode.wall_seconds, 1e-9)));
      },
      evaluation_env.get(), checkpointing);
  progress_line.finish();
  const RunState& progress = outcome.progress;
  if (stop.requested()) {
    save(false, progress);
    throw Error(fmt::format(
        "{} stopped the run after episode {}; {} holds it: `hdrl train --resume {}` continues it",
        stop.name(), progress.totals.episodes, checkpoint_path.string(), args.out));
  }

  const RunTotals& totals = progress.totals;
  nlohmann::json summary = run_summary("algo", args.algo, args.env, env_options, args.seed, totals);
  add_outcome(summary, plan, outcome);
  summary["config"] = to_json(config);
  recorder->write_summary(summary);
  // After the summary, which marks the run finished for an experiment: a kill in between leaves
  // the last checkpoint, from which --resume ends the run again as it ended.
  save(true, progress);
  std::cout << fmt::format(
      "{} on {} (seed {}): {} episodes, {} steps in {:.1f} s ({:.0f} steps/s, kernels: {}); mean "
      "return of the last {} episodes {}\nwrote {}/episodes.csv, {}/summary.json and {}\n",
      args.algo, args.env, args.seed, totals.episodes, totals.total_steps, totals.wall_seconds,
      totals.steps_per_second(), kernels().name, kAverageWindow,
      outcome.mean_return_last20 ? fmt::format("{:.2f}", *outcome.mean_return_last20)
                                 : std::string("n/a"),
      args.out, args.out, checkpoint_path.string());
  if (const auto& best = progress.best_evaluation) {
    std::cout << fmt::format(
        "greedy evaluation ({} episodes every {} steps): last {:.2f}, best {:.2f} at step {}; "
        "wrote {}/evaluations.csv\n",
        plan.evaluation->episodes, plan.evaluation->every_steps,
        progress.last_evaluation->mean_return, best->mean_return, best->total_steps, args.out);
  }
}

void train_from_scratch(const TrainArgs& args) {
  RunStart start{.env_options = parse_env_options(args.env_opts)};
  const TrainingPlan plan = build_plan(args);  // a bad flag is named before anything is made
  start.env = make_env(args.env, start.env_options);
  const Config config = training_config(args.algo, args.env, args.config_file, args.sets);
  report_task_defaults(args);
  start.agent =
      make_agent(args.algo, config, static_cast<int>(start.env->observation_space().size()),
                 start.env->action_space().n, args.seed);
  if (!args.init_from.empty()) {
    // Loaded straight into this run's agent: its shape is checked against this run's config.
    const SavedRun saved = read_saved_run(args.init_from);
    if (saved.run.args.algo != args.algo) {
      throw Error(fmt::format("--init-from {}: its agent is {}, this run's is {}", args.init_from,
                              saved.run.args.algo, args.algo));
    }
    restore_agent(saved.checkpoint, *start.agent);
    std::cout << fmt::format("starting from the agent of {} ({} episodes, {} steps)\n",
                             args.init_from, saved.checkpoint.progress.totals.episodes,
                             saved.checkpoint.progress.totals.total_steps);
  }
  train(args, plan, config, std::move(start));
}

void resume_run(const std::string& directory) {
  TrainedRun trained = load_trained_run(directory);
  if (trained.checkpoint.finished) {
    throw Error(
        fmt::format("the run in '{}' has finished ({} episodes): there is nothing to resume",
                    directory, trained.checkpoint.progress.totals.episodes));
  }
  TrainArgs args = trained.run.args;
  args.out = directory;
  if (trained.checkpoint.build != build_instruction_sets()) {
    std::cout << fmt::format(
        "note: the checkpoint was written by a build for {}, this one is for {}: the run goes on, "
        "but not bit for bit as it would have there\n",
        trained.checkpoint.build, build_instruction_sets());
  }
  std::cout << fmt::format("resuming {} on {} (seed {}) after episode {}\n", args.algo, args.env,
                           args.seed, trained.checkpoint.progress.totals.episodes);
  train(args, build_plan(args), trained.run.config,
        {.env_options = std::move(trained.env_options),
         .env = std::move(trained.env),
         .agent = std::move(trained.agent),
         .checkpoint = std::move(trained.checkpoint)});
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto resume_directory = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("train", "Train an agent on an environment and record the run");
  // Not required() in CLI11: --resume takes them from the checkpoint instead.
  auto* algo = cmd->add_option("--algo", args->algo,
                               fmt::format("Algorithm: {}", fmt::join(all_algorithms(), ", ")));
  auto* env = cmd->add_option("--env", args->env, "Environment name (see `hdrl envs`)");
  auto* episodes = cmd->add_option("--episodes", args->episodes, "Stop after N finished episodes");
  auto* steps = cmd->add_option("--steps", args->steps, "Stop after N environment steps");
  episodes->excludes(steps);
  auto* seed = cmd->add_option("--seed", args->seed, "Seed of the environment and the agent")
                   ->capture_default_str();
  auto* out = cmd->add_option(
      "--out", args->out, "Output directory for episodes.csv, summary.json and checkpoint.hdrl");
  auto* config = cmd->add_option("--config", args->config_file,
                                 "TOML file of config keys; a table [ALGO] holds keys for that "
                                 "algorithm alone (configs/zoo/)");
  auto* set =
      cmd->add_option("--set", args->sets, "Override one config key: key=value (repeatable)");
  auto* env_opt =
      cmd->add_option("--env-opt", args->env_opts, "Environment option: key=value (repeatable)");
  auto* solve_return = cmd->add_option(
      "--solve-return", args->solve_return,
      "Solve rule: stop once --solve-count episodes have returned at least this much");
  auto* solve_count =
      cmd->add_option("--solve-count", args->solve_count, "Solve rule: episodes needed")
          ->needs(solve_return);
  solve_return->needs(solve_count);
  auto* eval_every = cmd->add_option(
      "--eval-every", args->eval_every,
      "Every STEPS environment steps, evaluate the policy greedily (an ensemble by majority "
      "vote) on an environment of its own, into DIR/evaluations.csv; training is unchanged");
  auto* eval_episodes =
      cmd->add_option("--eval-episodes", args->eval_episodes, "Episodes of each evaluation")
          ->capture_default_str()
          ->needs(eval_every);
  auto* checkpoint_every = cmd->add_option(
      "--checkpoint-every", args->checkpoint_every,
      "Also save DIR/checkpoint.hdrl every N episodes (it is always saved at the end, and when "
      "SIGINT or SIGTERM stops the run at the end of its episode)");
  auto* init_from = cmd->add_option(
      "--init-from", args->init_from,
      "Start from the agent saved in another run's directory (same algorithm and shapes): "
      "fine-tuning, on this run's settings");
  auto* overwrite = cmd->add_flag("--overwrite", args->overwrite, "Replace a run already in --out");
  auto* resume = cmd->add_option(
      "--resume", *resume_directory,
      "Continue the run in DIR from its checkpoint, with the run's own settings, exactly as it "
      "would have gone on");
  for (CLI::Option* option :
       {algo, env, episodes, steps, seed, out, config, set, env_opt, solve_return, solve_count,
        eval_every, eval_episodes, checkpoint_every, init_from, overwrite}) {
    resume->excludes(option);
  }
  cmd->footer("Config keys (TOML files and --set use the same names):\n" + describe_keys());
  cmd->callback([args, resume_directory] {
    if (!resume_directory->empty()) return resume_run(*resume_directory);
    for (const auto& [flag, value] :
         {std::pair{"--algo", &args->algo}, {"--env", &args->env}, {"--out", &args->out}}) {
      if (value->empty()) throw Error(fmt::format("train needs {} (or --resume DIR)", flag));
    }
    if (!args->episodes && !args->steps) throw Error("train needs --episodes N or --steps N");
    train_from_scratch(*args);
  });
}

}  // namespace hdrl::cli

// hdrl eval: runs a fixed policy, the greedy policy of a trained agent (a run's checkpoint) or an
// exported C policy compiled as a shared library, for N episodes, recorded as `hdrl train` records a run (DIR/episodes.csv and DIR/summary.json),
// and prints the spread of the returns.

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "env_options.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/envs/wrappers.hpp"
#include "hdrl/error.hpp"
#include "hdrl/experiment/statistics.hpp"
#include "hdrl/export/policy_library.hpp"
#include "hdrl/run/greedy_policy.hpp"
#include "hdrl/run/make_policy.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/recorded_training.hpp"
#include "hdrl/run/run_recorder.hpp"
#include "hdrl/run/train_loop.hpp"
#include "progress_line.hpp"
#include "train_run.hpp"

namespace hdrl::cli {
namespace {

struct EvalArgs {
  std::string policy;
  std::string env;
  long long episodes = 0;
  std::uint64_t seed = 0;
  std::string out;
  std::vector<std::string> env_opts;
  std::string checkpoint;
  std::optional<int> member;
  std::string policy_library;
  bool overwrite = false;
};

// How the episodes ended, which the run's EpisodeRecords do not say: it reads each episode's last
// step as the environment reports it and passes everything through.
class EndingTally final : public EnvWrapper {
 public:
  using EnvWrapper::EnvWrapper;

  StepResult step(int action) override {
    StepResult result = EnvWrapper::step(action);
    if (result.terminated || result.truncated) {
      terminated += result.terminated ? 1 : 0;
      truncated += result.truncated ? 1 : 0;
      if (result.info.landed) landed = landed.value_or(0) + (*result.info.landed ? 1 : 0);
    }
    return result;
  }

  long long terminated = 0;
  long long truncated = 0;  // an episode can be both, if it ends on its last allowed step
  // The episodes that ended with the lander at rest; none for an environment without a lander.
  std::optional<long long> landed;
};

// The policy to run and the environment to run it on: a trained run's own unless --env names
// another of the same shapes.
struct PolicyOnEnv {
  std::string name;  // for the summary and the progress line
  std::unique_ptr<Agent> policy{};
  std::string env;
  EnvOptions env_options;
};

PolicyOnEnv trained_policy(const EvalArgs& args) {
  TrainedRun trained = load_trained_run(args.checkpoint);
  PolicyOnEnv chosen{.name = fmt::format("{} greedy ({})", trained.run.args.algo,
                                         args.member ? fmt::format("sub-model {}", *args.member)
                                                     : std::string("majority vote")),
                     .env = args.env.empty() ? trained.run.args.env : args.env,
                     .env_options = parse_env_options(args.env.empty() ? trained.run.args.env_opts
                                                                       : args.env_opts)};
  const std::unique_ptr<Env> env = make_env(chosen.env, chosen.env_options);
  if (env->observation_space().size() != trained.env->observation_space().size() ||
      env->action_space().n != trained.env->action_space().n) {
    throw Error(fmt::format(
        "--env {}: its observations have {} values and {} actions, the agent's {} has {} and {}",
        chosen.env, env->observation_space().size(), env->action_space().n, trained.run.args.env,
        trained.env->observation_space().size(), trained.env->action_space().n));
  }
  chosen.policy = std::make_unique<GreedyPolicy>(std::move(trained.agent), args.member);
  return chosen;
}

PolicyOnEnv fixed_policy(const EvalArgs& args) {
  if (args.env.empty()) throw Error("eval needs --env NAME");
  const EnvOptions env_options = parse_env_options(args.env_opts);
  const std::unique_ptr<Env> env = make_env(args.env, env_options);
  const int actions = env->action_space().n;
  if (!args.policy_library.empty()) {
    return {.name = fmt::format("exported policy {}", args.policy_library),
            .policy = std::make_unique<PolicyLibrary>(
                args.policy_library, static_cast<int>(env->observation_space().size()), actions),
            .env = args.env,
            .env_options = env_options};
  }
  return {.name = args.policy,
          .policy = make_policy(args.policy, args.env, actions, args.seed),
          .env = args.env,
          .env_options = env_options};
}

void run(const EvalArgs& args) {
  if (args.episodes <= 0) {
    throw Error(fmt::format("--episodes must be positive, got {}", args.episodes));
  }
  PolicyOnEnv chosen = args.checkpoint.empty() ? fixed_policy(args) : trained_policy(args);
  const EnvOptions& env_options = chosen.env_options;
  EndingTally env(make_env(chosen.env, env_options));
  Agent& policy = *chosen.policy;

  RunRecorder recorder(args.out, args.overwrite);
  std::vector<double> returns;
  ProgressLine progress;
  const TrainingOutcome outcome = train_and_record(
      env, policy, {.episodes = args.episodes}, args.seed, recorder,
      [&](const EpisodeRecord& episode, double mean_return_last20) {
        returns.push_back(episode.episode_return);
        progress.show(fmt::format("{} {} | episode {} | return {:g} | avg{} {:.1f}", chosen.name,
                                  chosen.env, episode.episode, episode.episode_return,
                                  kAverageWindow, mean_return_last20));
      });
  const RunTotals& totals = outcome.progress.totals;
  progress.finish();

  // The same spread as an experiment's over seeds: the sample standard deviation, undefined for
  // one episode.
  const Spread spread = spread_of(returns);
  const auto [min_return, max_return] = std::ranges::minmax(returns);
  nlohmann::json summary =
      run_summary("policy", chosen.name, chosen.env, env_options, args.seed, totals);
  if (!args.checkpoint.empty()) summary["checkpoint"] = args.checkpoint;
  summary.update({
      {"mean_return", spread.mean},
      {"std_return", spread.sd ? nlohmann::json(*spread.sd) : nlohmann::json(nullptr)},
      {"min_return", min_return},
      {"max_return", max_return},
      {"mean_return_last20", *outcome.mean_return_last20},
      {"terminated", env.terminated},
      {"truncated", env.truncated},
  });
  if (env.landed) summary["landed"] = *env.landed;
  recorder.write_summary(summary);

  std::cout << fmt::format(
      "{} on {} (seed {}): {} episodes, {} steps in {:.1f} s\n"
      "return: mean {:.2f}, std {}, min {:.2f}, max {:.2f}\n",
      chosen.name, chosen.env, args.seed, totals.episodes, totals.total_steps, totals.wall_seconds,
      spread.mean, spread.sd ? fmt::format("{:.2f}", *spread.sd) : std::string("n/a"), min_return,
      max_return);
  std::cout << fmt::format("ended: {} terminated, {} truncated", env.terminated, env.truncated);
  if (env.landed) {
    std::cout << fmt::format(
        "; landed (came to rest) in {} of {} ({:.0f}%)", *env.landed, totals.episodes,
        100.0 * static_cast<double>(*env.landed) / static_cast<double>(totals.episodes));
  }
  std::cout << fmt::format("\nwrote {}/episodes.csv and {}/summary.json\n", args.out, args.out);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand(
      "eval",
      "Run a fixed policy, or a trained agent's greedy policy, and record the episodes as `train` "
      "does");
  auto* policy = cmd->add_option(
      "--policy", args->policy, "Policy: heuristic (LunarLander only) or random (any environment)");
  cmd->add_option(
      "--env", args->env,
      "Environment name (see `hdrl envs`); with --checkpoint, the run's own by default");
  cmd->add_option("--episodes", args->episodes, "Number of episodes")->required();
  cmd->add_option("--seed", args->seed, "Seed of the environment and the random policy")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory for episodes.csv and summary.json")
      ->required();
  cmd->add_option("--env-opt", args->env_opts, "Environment option: key=value (repeatable)");
  auto* checkpoint = cmd->add_option(
      "--checkpoint", args->checkpoint,
      "A training run's directory: its saved agent acts greedily (an ensemble by majority vote)");
  cmd->add_option("--member", args->member,
                  "With --checkpoint: sub-model I of the ensemble acts alone, instead of the vote")
      ->needs(checkpoint);
  auto* library = cmd->add_option(
      "--policy-library", args->policy_library,
      "An exported policy (hdrl export) compiled as a shared library: cc -std=c99 -O2 -shared "
      "-fPIC hdrl_policy.c -lm -o policy.so");
  checkpoint->excludes(policy);
  library->excludes(policy, checkpoint);
  cmd->add_flag("--overwrite", args->overwrite, "Replace a run already in --out");
  cmd->callback([args] {
    if (args->policy.empty() && args->checkpoint.empty() && args->policy_library.empty()) {
      throw Error(
          "eval needs --policy heuristic, --policy random, --checkpoint DIR or --policy-library "
          "FILE");
    }
    run(*args);
  });
}

}  // namespace hdrl::cli

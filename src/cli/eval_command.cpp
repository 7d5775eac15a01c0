// hdrl eval: runs a fixed policy, the greedy policy of a trained agent (a run's checkpoint) or an
// exported C policy compiled as a shared library, for N episodes, recorded as `hdrl train` records
// a run (DIR/episodes.csv and DIR/summary.json), and prints the spread of the returns.

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chosen_policy.hpp"
#include "commands.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/envs/wrappers.hpp"
#include "hdrl/error.hpp"
#include "hdrl/experiment/statistics.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/recorded_training.hpp"
#include "hdrl/run/run_recorder.hpp"
#include "hdrl/run/train_loop.hpp"
#include "progress_line.hpp"

namespace hdrl::cli {
namespace {

struct EvalArgs {
  PolicyOptions choice;
  long long episodes = 0;
  std::string out;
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

void run(const EvalArgs& args) {
  if (args.episodes <= 0) {
    throw Error(fmt::format("--episodes must be positive, got {}", args.episodes));
  }
  PolicyOnEnv chosen = choose_policy(args.choice);
  const EnvOptions& env_options = chosen.env_options;
  EndingTally env(make_env(chosen.env, env_options));
  Agent& policy = *chosen.policy;

  RunRecorder recorder(args.out, args.overwrite);
  std::vector<double> returns;
  ProgressLine progress;
  const TrainingOutcome outcome = train_and_record(
      env, policy, {.episodes = args.episodes}, args.choice.seed, recorder,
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
      run_summary("policy", chosen.name, chosen.env, env_options, args.choice.seed, totals);
  if (!args.choice.checkpoint.empty()) summary["checkpoint"] = args.choice.checkpoint;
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
      chosen.name, chosen.env, args.choice.seed, totals.episodes, totals.total_steps,
      totals.wall_seconds, spread.mean,
      spread.sd ? fmt::format("{:.2f}", *spread.sd) : std::string("n/a"), min_return, max_return);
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
  const auto [policy, checkpoint] = add_policy_options(*cmd, args->choice);
  cmd->add_option("--episodes", args->episodes, "Number of episodes")->required();
  cmd->add_option("--seed", args->choice.seed, "Seed of the environment and the random policy")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory for episodes.csv and summary.json")
      ->required();
  auto* library = cmd->add_option(
      "--policy-library", args->choice.policy_library,
      "An exported policy (hdrl export) compiled as a shared library: cc -std=c99 -O2 -shared "
      "-fPIC hdrl_policy.c -lm -o policy.so");
  library->excludes(policy, checkpoint);
  cmd->add_flag("--overwrite", args->overwrite, "Replace a run already in --out");
  cmd->callback([args] {
    if (args->choice.policy.empty() && args->choice.checkpoint.empty() &&
        args->choice.policy_library.empty()) {
      throw Error(
          "eval needs --policy heuristic, --policy random, --checkpoint DIR or --policy-library "
          "FILE");
    }
    run(*args);
  });
}

}  // namespace hdrl::cli

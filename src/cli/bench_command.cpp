// hdrl bench: how fast each algorithm trains on this machine, as `hdrl train` trains it (the
// same presets, task defaults, --config and --set) but writing nothing. Every repetition builds
// the agent afresh from the same seed, so that the repetitions do the same work and differ only
// by the machine's noise; the algorithms take turns, in a rotating order, so that a shared
// machine's drifts fall on all of them alike. Medians, and their ratios to the first algorithm.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "commands.hpp"
#include "env_options.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/step_schedule.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/experiment/statistics.hpp"
#include "hdrl/hdc/kernels.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/training_speed.hpp"
#include "progress_line.hpp"

namespace hdrl::cli {
namespace {

struct BenchArgs {
  std::vector<std::string> algos{"bqhd"};
  std::string env = "CartPole-v1";
  long long steps = 5000;
  long long warmup = 1000;
  int reps = 5;
  std::uint64_t seed = 0;
  std::string config_file;
  std::vector<std::string> sets;
  std::vector<std::string> env_opts;
  bool json = false;
};

struct AlgorithmUnderTest {
  std::string algo;
  Config config;
  std::vector<double> steps_per_second;  // one per repetition
};

void check(const BenchArgs& args) {
  for (const auto& [flag, value] : {std::pair{"--steps", args.steps}, {"--reps", args.reps}}) {
    if (value <= 0) throw Error(fmt::format("{} must be positive, got {}", flag, value));
  }
  if (args.warmup < 0)
    throw Error(fmt::format("--warmup must not be negative, got {}", args.warmup));
  std::set<std::string> seen;
  for (const std::string& algo : args.algos) {
    if (!seen.insert(algo).second) throw Error(fmt::format("--algos names {} twice", algo));
  }
}

// A warm-up that ends before the updates begin would time steps that make none. On stderr, so
// that --json's stdout stays one object.
void warn_of_late_updates(const AlgorithmUnderTest& tested, long long warmup) {
  const std::optional<long long> first_update = first_update_step(tested.config);
  if (!first_update) {
    std::cerr << fmt::format(
        "note: {}'s updates start after {} episodes, which the {}-step warm-up may not reach\n",
        tested.algo, tested.config.learning_starts, warmup);
  } else if (*first_update > warmup + 1) {
    std::cerr << fmt::format(
        "note: {}'s updates start at step {}, after the {}-step warm-up: some timed steps make "
        "none\n",
        tested.algo, *first_update, warmup);
  }
}

double time_one(const BenchArgs& args, const EnvOptions& env_options,
                const AlgorithmUnderTest& tested) {
  std::unique_ptr<Env> env = make_env(args.env, env_options);
  std::unique_ptr<Agent> agent =
      make_agent(tested.algo, tested.config, static_cast<int>(env->observation_space().size()),
                 env->action_space().n, args.seed);
  return time_training(*env, *agent, args.warmup, args.steps, args.seed).steps_per_second();
}

void print_table(const BenchArgs& args, const std::vector<AlgorithmUnderTest>& tested) {
  std::cout << fmt::format(
      "{}, {} steps timed after a {}-step warm-up, seed {}, medians of {} repetitions, kernels: "
      "{}\n",
      args.env, args.steps, args.warmup, args.seed, args.reps, kernels().name);
  std::cout << fmt::format("{:<6} {:>10} {:>10} {:>21} {:>9}\n", "algo", "steps/s", "us/step",
                           "slowest .. fastest", fmt::format("/ {}", tested.front().algo));
  const double first = spread_of(tested.front().steps_per_second).median;
  for (const AlgorithmUnderTest& t : tested) {
    const double median = spread_of(t.steps_per_second).median;
    const auto [slowest, fastest] = std::ranges::minmax(t.steps_per_second);
    std::cout << fmt::format("{:<6} {:>10.0f} {:>10.2f} {:>21} {:>8.2f}x\n", t.algo, median,
                             1e6 / median, fmt::format("{:.0f} .. {:.0f}", slowest, fastest),
                             median / first);
  }
}

void print_json(const BenchArgs& args, const std::vector<AlgorithmUnderTest>& tested) {
  nlohmann::json results = nlohmann::json::array();
  for (const AlgorithmUnderTest& t : tested) {
    const double median = spread_of(t.steps_per_second).median;
    results.push_back({{"algo", t.algo},
                       {"steps_per_second", t.steps_per_second},
                       {"median_steps_per_second", median},
                       {"median_us_per_step", 1e6 / median}});
  }
  const nlohmann::json report = {
      {"env", args.env},   {"timed_steps", args.steps}, {"warmup_steps", args.warmup},
      {"seed", args.seed}, {"repetitions", args.reps},  {"kernels", kernels().name},
      {"results", results}};
  std::cout << report.dump() << '\n';
}

void run(const BenchArgs& args) {
  check(args);
  const EnvOptions env_options = parse_env_options(args.env_opts);
  make_env(args.env, env_options);  // an unknown environment is named before any config
  std::vector<AlgorithmUnderTest> tested;
  for (const std::string& algo : args.algos) {
    tested.push_back({algo, training_config(algo, args.env, args.config_file, args.sets), {}});
  }
  for (const AlgorithmUnderTest& t : tested) warn_of_late_updates(t, args.warmup);
  ProgressLine progress;
  const auto count = static_cast<int>(tested.size());
  for (int rep = 0; rep < args.reps; ++rep) {
    for (int turn = 0; turn < count; ++turn) {
      AlgorithmUnderTest& t = tested[static_cast<std::size_t>((rep + turn) % count)];
      progress.show(
          fmt::format("bench {} | repetition {} of {} | {}", args.env, rep + 1, args.reps, t.algo),
          true);
      t.steps_per_second.push_back(time_one(args, env_options, t));
    }
  }
  progress.finish();
  if (args.json) {
    print_json(args, tested);
  } else {
    print_table(args, tested);
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench",
      "Measure training speed here: environment steps per second of each algorithm, trained as "
      "`train` trains it, writing nothing");
  cmd->add_option(
         "--algos", args->algos,
         fmt::format("Algorithms to time, comma-separated: {}", fmt::join(all_algorithms(), ", ")))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--env", args->env, "Environment name (see `hdrl envs`)")->capture_default_str();
  cmd->add_option("--steps", args->steps, "Environment steps timed per repetition")
      ->capture_default_str();
  cmd->add_option("--warmup", args->warmup,
                  "Steps trained before the clock starts, so that the replay buffer holds a "
                  "minibatch and every timed step makes its update")
      ->capture_default_str();
  cmd->add_option("--reps", args->reps, "Repetitions of each algorithm, interleaved")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every repetition's environment and agent")
      ->capture_default_str();
  cmd->add_option("--config", args->config_file, "TOML file of config keys, as for `train`");
  cmd->add_option("--set", args->sets, "Override one config key: key=value (repeatable)");
  cmd->add_option("--env-opt", args->env_opts, "Environment option: key=value (repeatable)");
  cmd->add_flag("--json", args->json,
                "Print one JSON object (every repetition's steps/s and the medians) instead of "
                "the table");
  cmd->callback([args] { run(*args); });
}

}  // namespace hdrl::cli

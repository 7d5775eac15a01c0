// hdrl experiment NAME: every trial of one of the paper's tables or figures (experiments/
// NAME.toml), in parallel child processes, resumable, then the aggregate and the plots.

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <numeric>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "child_processes.hpp"
#include "commands.hpp"
#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/config.hpp"
#include "hdrl/error.hpp"
#include "hdrl/experiment/aggregate.hpp"
#include "hdrl/experiment/experiment_spec.hpp"
#include "hdrl/experiment/merge_aggregates.hpp"
#include "progress_line.hpp"

namespace hdrl::cli {
namespace {

namespace fs = std::filesystem;

struct ExperimentArgs {
  std::string name;
  bool quick = false;
  std::optional<int> seeds;
  std::optional<int> jobs;
  std::vector<std::string> algos;
  std::vector<std::string> envs;
  std::string out;
  std::string experiments = HDRL_SOURCE_DIR "/experiments";
  bool plot = true;
  bool finished_only = false;
  std::vector<std::string> merge;
};

// A trial's identity on disk: reused on a rerun only if it was run with the same arguments.
nlohmann::json trial_identity(const Trial& trial) {
  return {{"arguments", trial.train_arguments()}};
}

enum class TrialState { finished, pending };

TrialState state_of(const fs::path& directory, const Trial& trial) {
  const fs::path identity_file = directory / "trial.json";
  if (!fs::exists(directory / "summary.json")) return TrialState::pending;
  std::ifstream in(identity_file);
  const nlohmann::json identity = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (identity != trial_identity(trial)) {
    throw Error(fmt::format(
        "'{}' holds a finished trial run with other settings than this experiment's: choose "
        "another --out, or delete that directory to run it again",
        directory.string()));
  }
  return TrialState::finished;
}

std::string label(const Trial& trial) {
  return fmt::format("{}{} {} seed {}", trial.variant == "default" ? "" : trial.variant + " ",
                     trial.algo, trial.env, trial.seed);
}

std::string duration(double seconds) {
  const auto total = static_cast<long long>(seconds + 0.5);
  if (total < 60) return fmt::format("{}s", total);
  if (total < 3600) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}h{:02}m", total / 3600, (total / 60) % 60);
}

// Time left, from the finished trials' durations: the same algorithm and environment if any
// finished, else the same algorithm, else all of them.
class Forecast {
 public:
  void add(const Trial& trial, double seconds) {
    by_key_[trial.algo + "/" + trial.env].push_back(seconds);
    by_key_[trial.algo].push_back(seconds);
    by_key_[""].push_back(seconds);
  }
  std::optional<double> expected(const Trial& trial) const {
    for (const std::string& key : {trial.algo + "/" + trial.env, trial.algo, std::string()}) {
      if (const auto found = by_key_.find(key); found != by_key_.end()) {
        const auto& list = found->second;
        return std::accumulate(list.begin(), list.end(), 0.0) / static_cast<double>(list.size());
      }
    }
    return std::nullopt;
  }

 private:
  std::map<std::string, std::vector<double>> by_key_;
};

class Progress {
 public:
  Progress(const std::vector<Trial>& pending, std::size_t finished_before, int jobs)
      : pending_(pending), done_(finished_before), total_(finished_before + pending.size()),
        jobs_(jobs), start_(std::chrono::steady_clock::now()) {}

  void started(std::size_t index) { running_[index] = std::chrono::steady_clock::now(); }

  void finished(std::size_t index, int exit_code, double seconds) {
    running_.erase(index);
    ++done_;
    if (exit_code == 0) forecast_.add(pending_[index], seconds);
    line_.print(fmt::format("[{}/{}] {} {} in {} · {}", done_, total_, label(pending_[index]),
                            exit_code == 0 ? "done" : fmt::format("FAILED (exit {})", exit_code),
                            duration(seconds), status()));
  }

  void tick() { line_.show(status()); }
  void finish() { line_.finish(); }

 private:
  std::string status() const {
    const std::size_t left = total_ - done_ - running_.size();
    return fmt::format("{} done, {} running, {} left · {} elapsed · {}", done_, running_.size(),
                       left, duration(elapsed(start_)), time_left());
  }

  static double elapsed(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  }

  std::string time_left() const {
    double work = 0.0;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      const bool is_running = running_.contains(i);
      const bool is_done = !is_running && i < next_unstarted();
      if (is_done) continue;
      const auto expected = forecast_.expected(pending_[i]);
      if (!expected) return "time left unknown until a trial finishes";
      work += is_running ? std::max(*expected - elapsed(running_.at(i)), 0.0) : *expected;
    }
    return fmt::format("about {} left", duration(work / jobs_));
  }

  // Trials start in order, so every index below the highest started one has started.
  std::size_t next_unstarted() const {
    return running_.empty() ? done_ - (total_ - pending_.size()) : running_.rbegin()->first + 1;
  }

  const std::vector<Trial>& pending_;
  std::size_t done_;
  std::size_t total_;
  int jobs_;
  std::chrono::steady_clock::time_point start_;
  std::map<std::size_t, std::chrono::steady_clock::time_point> running_;
  Forecast forecast_;
  ProgressLine line_;
};

void write_identity(const fs::path& directory, const Trial& trial) {
  fs::create_directories(directory);
  std::ofstream out(directory / "trial.json", std::ios::trunc);
  out << trial_identity(trial).dump(2) << '\n';
  if (!out) throw Error(fmt::format("cannot write '{}'", (directory / "trial.json").string()));
}

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

void run_trials(const std::vector<Trial>& pending, std::size_t finished_before, int jobs,
                const fs::path& out) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  std::vector<ChildCommand> commands;
  for (const Trial& trial : pending) {
    const fs::path directory = out / trial.directory();
    write_identity(directory, trial);
    std::vector<std::string> arguments = trial.train_arguments();
    // An unfinished trial starts over: trials are deterministic, so it ends as it would have.
    arguments.insert(arguments.end(), {"--out", directory.string(), "--overwrite"});
    commands.push_back({self, arguments, directory / "log.txt"});
  }
  Progress progress(pending, finished_before, jobs);
  std::vector<std::string> failures;
  ChildEvents events{
      .started = [&](std::size_t index) { progress.started(index); },
      .finished =
          [&](std::size_t index, int exit_code, double seconds) {
            progress.finished(index, exit_code, seconds);
            if (exit_code != 0) {
              failures.push_back(fmt::format("{}: {}", commands[index].log.string(),
                                             last_line(commands[index].log)));
            }
          },
      .tick = isatty(STDOUT_FILENO) == 1 ? std::function<void()>([&] { progress.tick(); })
                                         : std::function<void()>(),
  };
  run_children(commands, jobs, events);
  progress.finish();
  if (!failures.empty()) {
    throw Error(fmt::format("{} of {} trials failed (finished ones are kept; a rerun retries "
                            "the rest):\n  {}",
                            failures.size(), pending.size(), fmt::join(failures, "\n  ")));
  }
}

void plot(const fs::path& out) {
  const char* configured = std::getenv("HDRL_PYTHON");
  const std::string python = configured ? configured : HDRL_PYTHON;
  const std::string script = HDRL_SOURCE_DIR "/scripts/plot_experiment.py";
  const std::string command = fmt::format("'{}' '{}' '{}'", python, script, out.string());
  if (std::system(command.c_str()) != 0) {
    throw Error(fmt::format("plotting failed ({}); the aggregate CSV and JSON are written. It "
                            "needs matplotlib (Debian: python3-matplotlib); set HDRL_PYTHON to "
                            "a python3 that has it, or pass --no-plot",
                            command));
  }
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("cannot read '{}'", file.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(fmt::format("'{}' is not JSON: {}", file.string(), e.what()));
  }
}

void print_results(const fs::path& out) {
  std::ifstream in(out / "aggregate.json");
  const nlohmann::json aggregate = nlohmann::json::parse(in);
  for (const auto& group : aggregate["groups"]) {
    const auto& metrics = group["metrics"];
    std::string line = fmt::format("  {} {} {}:", group["variant"].get<std::string>(),
                                   group["algo"].get<std::string>(),
                                   group["env"].get<std::string>());
    auto add = [&](const char* name, const char* format_label, double scale) {
      if (!metrics.contains(name)) return;
      const auto& m = metrics[name];
      line += fmt::format(" {} {:.4g}", format_label, scale * m["mean"].get<double>());
      if (!m["sd"].is_null()) line += fmt::format(" ± {:.3g}", scale * m["sd"].get<double>());
    };
    add("final_return", "final return", 1.0);
    add("solved", "solved", 100.0);
    add("solved_episode", "% · solved at episode", 1.0);
    add("us_per_step", "· µs/step", 1.0);
    add("speedup", "· speed-up", 1.0);
    add("wall_seconds", "· wall s", 1.0);
    std::cout << line << '\n';
  }
}

// The trials of the configurations none of whose trials is pending: a configuration with
// some seeds unfinished is left out whole, so that no mean is over fewer seeds than it says.
// None is an error unless earlier aggregates are merged in.
std::vector<Trial> trials_of_finished_configurations(const ExperimentSpec& spec,
                                                  const std::vector<Trial>& trials,
                                                  const std::vector<Trial>& pending,
                                                  const fs::path& out, bool merging) {
  auto configuration = [](const Trial& trial) {
    return std::tuple(trial.variant, trial.algo, trial.env);
  };
  std::set<std::tuple<std::string, std::string, std::string>> unfinished;
  std::set<std::tuple<std::string, std::string, std::string>> all;
  for (const Trial& trial : pending) unfinished.insert(configuration(trial));
  for (const Trial& trial : trials) all.insert(configuration(trial));
  std::vector<Trial> finished;
  std::copy_if(trials.begin(), trials.end(), std::back_inserter(finished),
               [&](const Trial& trial) { return !unfinished.contains(configuration(trial)); });
  if (finished.empty() && !merging) {
    throw Error(fmt::format("no configuration of experiment '{}' has finished all its trials in {}",
                            spec.name, out.string()));
  }
  std::cout << fmt::format(
      "experiment {}: aggregating the {} of {} configurations whose trials have all finished, "
      "in {} (aggregate.json lists the rest under left_out)\n",
      spec.name, all.size() - unfinished.size(), all.size(), out.string());
  return finished;
}

// Said once, before any trial starts, rather than by every DQN trial as it fails.
void refuse_missing_dqn_agents(const ExperimentSpec& spec) {
  if (dqn_agents_built()) return;
  const auto& dqns = dqn_algorithms();
  std::vector<std::string> named;
  std::copy_if(spec.algos.begin(), spec.algos.end(), std::back_inserter(named),
               [&](const std::string& algo) {
                 return std::find(dqns.begin(), dqns.end(), algo) != dqns.end();
               });
  if (named.empty()) return;
  throw Error(fmt::format(
      "experiment '{}' runs {}, and this build of hdrl has no DQN agents (configured with "
      "HDRL_WITH_TORCH=OFF): give --algos without them, or rebuild with libtorch-dev installed",
      spec.name, fmt::join(named, ", ")));
}

void run(const ExperimentArgs& args) {
  ExperimentSpec spec = load_experiment(args.experiments, args.name, args.quick);
  if (args.seeds) {
    if (*args.seeds < 1) throw Error(fmt::format("--seeds must be positive, got {}", *args.seeds));
    spec.seeds = *args.seeds;
  }
  keep_only(spec, args.algos, args.envs);
  refuse_missing_dqn_agents(spec);
  const int jobs = args.jobs.value_or(
      spec.jobs.value_or(std::max(1, static_cast<int>(std::thread::hardware_concurrency()))));
  if (jobs < 1) throw Error(fmt::format("--jobs must be positive, got {}", jobs));
  const fs::path out = !args.out.empty() ? fs::path(args.out)
                                         : fs::path("results") /
                                               (args.quick ? spec.name + "-quick" : spec.name);

  const std::vector<Trial> trials = spec.trials();
  std::vector<Trial> pending;
  for (const Trial& trial : trials) {
    if (state_of(out / trial.directory(), trial) == TrialState::pending) pending.push_back(trial);
  }
  const std::vector<Trial> aggregated =
      args.finished_only
          ? trials_of_finished_configurations(spec, trials, pending, out, !args.merge.empty())
          : trials;
  if (!args.finished_only) {
    std::cout << fmt::format(
                     "experiment {}{}: {} trials ({} finished before), {} at a time, in {}\n",
                     spec.name, args.quick ? " (quick)" : "", trials.size(),
                     trials.size() - pending.size(), jobs, out.string())
              << std::flush;
    run_trials(pending, trials.size() - pending.size(), jobs, out);
  }

  std::vector<TrialResult> results;
  for (const Trial& trial : aggregated) results.push_back(read_trial_result(out, trial));
  nlohmann::json combined = aggregate(spec, results, args.quick);
  for (const std::string& earlier : args.merge) {
    const std::size_t before = combined["groups"].size();
    combined = merge_aggregates(spec, std::move(combined), read_json(earlier), earlier);
    std::cout << fmt::format("merged {} configurations' results from {}\n",
                             combined["groups"].size() - before, earlier);
  }
  fs::create_directories(out);
  write_aggregate(combined, spec, results, out);
  print_results(out);
  if (args.plot && !spec.plots.empty()) plot(out);
  std::cout << fmt::format("wrote {}/aggregate.csv, aggregate.json, curves.csv{}\n", out.string(),
                           args.plot && !spec.plots.empty() ? " and the plots" : "");
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto args = std::make_shared<ExperimentArgs>();
  auto* cmd = app.add_subcommand(
      "experiment", "Run one of the paper's tables or figures: every trial, the aggregate, plots");
  cmd->add_option("name", args->name, "Experiment (a file NAME.toml in --experiments)")
      ->required();
  cmd->add_flag("--quick", args->quick, "A few seconds' size of the experiment (its [quick] table)");
  cmd->add_option("--seeds", args->seeds, "Seeds 0..N-1 per configuration (default: the file's)");
  cmd->add_option("--jobs", args->jobs, "Trials at a time (default: the file's, else all cores)");
  cmd->add_option("--algos", args->algos, "Only these of its algorithms (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--envs", args->envs, "Only these of its environments (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--out", args->out, "Output directory (default: results/NAME, quick: "
                                      "results/NAME-quick)");
  cmd->add_option("--experiments", args->experiments, "Directory of experiment files")
      ->capture_default_str();
  cmd->add_flag("!--no-plot", args->plot, "Skip the matplotlib plots");
  cmd->add_flag("--finished-only", args->finished_only,
                "Run no trial: aggregate and plot the configurations whose trials have all "
                "finished (aggregate.json names the rest under left_out)");
  cmd->add_option("--merge", args->merge,
                  "Also aggregate the groups of an earlier aggregate.json of this experiment "
                  "(another sitting's) for the configurations DIR has no results of; where both "
                  "have one, their per-seed results must agree")
      ->check(CLI::ExistingFile);
  cmd->footer(
      "Trials run as separate `hdrl train` processes under DIR/trials/. A rerun skips the "
      "finished ones and starts the unfinished ones over, so an interrupted experiment loses "
      "nothing it had finished.");
  cmd->callback([args] { run(*args); });
}

}  // namespace hdrl::cli

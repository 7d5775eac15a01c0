// hdrl experiment NAME: every trial of one of the paper's tables or figures (experiments/
// NAME.toml), in parallel child processes, resumable, then the aggregate and the plots.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/config.hpp"
#include "hdrl/error.hpp"
#include "hdrl/experiment/aggregate.hpp"
#include "hdrl/experiment/aggregate_json.hpp"
#include "hdrl/experiment/experiment_spec.hpp"
#include "hdrl/experiment/merge_aggregates.hpp"
#include "hdrl/experiment/resume.hpp"
#include "hdrl/experiment/trial_runner.hpp"
#include "mpi_job.hpp"
#include "plot_script.hpp"
#include "progress_line.hpp"

namespace hdrl::cli {
namespace {

namespace fs = std::filesystem;

struct ExperimentArgs {
  std::string name;
  bool quick = false;
  std::optional<int> seeds;
  int first_seed = 0;
  std::optional<int> jobs;
  std::vector<std::string> algos;
  std::vector<std::string> envs;
  std::vector<std::string> variants;
  std::string out;
  std::string experiments = (data_directory() / "experiments").string();
  bool plot = true;
  bool finished_only = false;
  std::vector<std::string> merge;
  std::vector<std::string> merge_algos;
};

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

std::string status_text(const RunStatus& status) {
  return fmt::format("{} done, {} running, {} left · {} elapsed · {}", status.done, status.running,
                     status.left, duration(status.elapsed_seconds),
                     status.seconds_left
                         ? fmt::format("about {} left", duration(*status.seconds_left))
                         : "time left unknown until a trial finishes");
}

// How a trial ended, for the progress lines of one process and of an MPI job alike.
std::string trial_outcome(const Trial& trial, int exit_code, double seconds) {
  return fmt::format("{} {} in {}", label(trial),
                     exit_code == 0 ? "done" : fmt::format("FAILED (exit {})", exit_code),
                     duration(seconds));
}

// One line per trial; on a terminal also a live line of the run's state below them.
void run_with_progress(const std::vector<Trial>& pending, const std::vector<Trial>& finished_before,
                       int jobs, const fs::path& out) {
  ProgressLine line;
  const TrialEvents events{
      .finished =
          [&](const Trial& trial, int exit_code, double seconds, const RunStatus& status) {
            line.print(fmt::format("[{}/{}] {} · {}", status.done, status.total,
                                   trial_outcome(trial, exit_code, seconds), status_text(status)));
          },
      .tick = isatty(STDOUT_FILENO) == 1
                  ? std::function<void(const RunStatus&)>(
                        [&](const RunStatus& status) { line.show(status_text(status)); })
                  : std::function<void(const RunStatus&)>(),
  };
  try {
    run_trials(fs::read_symlink("/proc/self/exe"), pending, finished_before, jobs, out, events);
  } catch (const Error&) {
    line.finish();
    throw;
  }
  line.finish();
}

// The experiment's pending trials shared by the processes of an MPI job (mpi_job.hpp), each
// reporting the ones it ran. Returns whether this process goes on to aggregate: rank 0, once
// every trial has finished; throws hdrl::Error there naming the trials that failed.
bool run_in_job(MpiJob& job, const ExperimentSpec& spec, const std::vector<Trial>& trials,
                const fs::path& out, bool quick) {
  const std::vector<std::size_t> plan = job.share_plan([&] {
    std::set<fs::path> pending;
    for (const Trial& trial : pending_trials(trials, out)) pending.insert(trial.directory());
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < trials.size(); ++i) {
      if (pending.contains(trials[i].directory())) indices.push_back(i);
    }
    return indices;
  });
  if (job.is_root()) {
    std::cout << fmt::format(
                     "experiment {}{}: {} trials ({} finished before), shared by the {} processes "
                     "of an MPI job, in {}\n",
                     spec.name, quick ? " (quick)" : "", trials.size(), trials.size() - plan.size(),
                     job.size(), out.string())
              << std::flush;
  }
  const TrialEvents events{
      .finished =
          [&](const Trial& trial, int exit_code, double seconds, const RunStatus&) {
            std::cout << fmt::format("[rank {}] {}\n", job.rank(),
                                     trial_outcome(trial, exit_code, seconds))
                      << std::flush;
          },
      .tick = {}};
  const std::vector<std::string> failures = job.run_shared(plan, [&](std::size_t index) {
    try {
      run_trials(fs::read_symlink("/proc/self/exe"), {trials[index]}, {}, 1, out, events);
      return std::vector<std::string>{};
    } catch (const Error& failed) {
      return std::vector<std::string>{failed.what()};
    }
  });
  if (!job.is_root()) return false;
  if (!failures.empty()) throw Error(fmt::format("{}", fmt::join(failures, "\n")));
  return true;
}

void plot(const fs::path& out) {
  run_plot_script("plot_experiment.py", {out.string()},
                  "The aggregate CSV and JSON are written; --no-plot skips the plots");
}

void print_results(const Aggregate& aggregate) {
  for (const GroupSummary& group : aggregate.groups) {
    std::string line = fmt::format("  {} {} {}:", group.variant, group.algo, group.env);
    auto add = [&](const char* name, const char* format_label, double scale) {
      const auto found = group.metrics.find(name);
      if (found == group.metrics.end()) return;
      const Spread& spread = found->second.spread;
      line += fmt::format(" {} {:.4g}", format_label, scale * spread.mean);
      if (spread.sd) line += fmt::format(" ± {:.3g}", scale * *spread.sd);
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

// The trials to aggregate with --finished-only. None is an error unless earlier aggregates are
// merged in.
std::vector<Trial> trials_of_finished_configurations(const ExperimentSpec& spec,
                                                     const std::vector<Trial>& trials,
                                                     const std::vector<Trial>& pending,
                                                     const fs::path& out, bool merging) {
  FinishedConfigurations finished = finished_configurations(trials, pending);
  if (finished.trials.empty() && !merging) {
    throw Error(fmt::format("no configuration of experiment '{}' has finished all its trials in {}",
                            spec.name, out.string()));
  }
  std::cout << fmt::format(
      "experiment {}: aggregating the {} of {} configurations whose trials have all finished, "
      "in {} (aggregate.json lists the rest under left_out)\n",
      spec.name, finished.finished, finished.total, out.string());
  return std::move(finished.trials);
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

// results/NAME, NAME-quick, and NAME-seeds-S for other seeds than the tuning ones, so that
// held-out results never share an aggregate with the seeds they were tuned on.
fs::path default_out(const ExperimentSpec& spec, bool quick) {
  std::string name = spec.name;
  if (quick) name += "-quick";
  if (spec.first_seed != 0) name += fmt::format("-seeds-{}", spec.first_seed);
  return fs::path("results") / name;
}

void run(const ExperimentArgs& args) {
  ExperimentSpec spec = load_experiment(args.experiments, args.name, args.quick);
  if (args.seeds) {
    if (*args.seeds < 1) throw Error(fmt::format("--seeds must be positive, got {}", *args.seeds));
    spec.seeds = *args.seeds;
  }
  if (args.first_seed < 0) {
    throw Error(fmt::format("--first-seed must be 0 or more, got {}", args.first_seed));
  }
  spec.first_seed = args.first_seed;
  keep_only(spec, args.algos, args.envs, args.variants);
  refuse_missing_dqn_agents(spec);
  const int jobs = args.jobs.value_or(
      spec.jobs.value_or(std::max(1, static_cast<int>(std::thread::hardware_concurrency()))));
  if (jobs < 1) throw Error(fmt::format("--jobs must be positive, got {}", jobs));
  const fs::path out = !args.out.empty() ? fs::path(args.out) : default_out(spec, args.quick);

  const std::vector<Trial> trials = spec.trials();
  const std::unique_ptr<MpiJob> job = MpiJob::join();
  if (job) {
    if (args.jobs) {
      throw Error(
          "--jobs: in an MPI job each process runs one trial at a time; start as many "
          "processes as trials should run at once (mpirun -np P)");
    }
    if (!args.finished_only && !run_in_job(*job, spec, trials, out, args.quick)) return;
    if (!job->is_root()) return;  // rank 0 alone aggregates and plots
  }
  const std::vector<Trial> pending = pending_trials(trials, out);
  const std::vector<Trial> aggregated =
      args.finished_only
          ? trials_of_finished_configurations(spec, trials, pending, out, !args.merge.empty())
          : trials;
  if (!args.finished_only && !job) {
    std::cout << fmt::format(
                     "experiment {}{}: {} trials ({} finished before), {} at a time, in {}\n",
                     spec.name, args.quick ? " (quick)" : "", trials.size(),
                     trials.size() - pending.size(), jobs, out.string())
              << std::flush;
    run_with_progress(pending, finished_trials(trials, pending), jobs, out);
  }

  std::vector<TrialResult> results;
  for (const Trial& trial : aggregated) results.push_back(read_trial_result(out, trial));
  Aggregate combined = aggregate(spec, results, args.quick);
  for (const std::string& earlier : args.merge) {
    const std::size_t before = combined.groups.size();
    combined =
        merge_aggregates(spec, std::move(combined),
                         only_algorithms(read_aggregate(earlier), args.merge_algos), earlier);
    std::cout << fmt::format("merged {} configurations' results from {}\n",
                             combined.groups.size() - before, earlier);
  }
  fs::create_directories(out);
  write_aggregate(combined, spec, results, out);
  print_results(combined);
  if (args.plot && !spec.plots.empty()) plot(out);
  std::cout << fmt::format("wrote {}/aggregate.csv, aggregate.json, curves.csv{}\n", out.string(),
                           args.plot && !spec.plots.empty() ? " and the plots" : "");
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto args = std::make_shared<ExperimentArgs>();
  auto* cmd = app.add_subcommand(
      "experiment", "Run one of the paper's tables or figures: every trial, the aggregate, plots");
  cmd->add_option("name", args->name, "Experiment (a file NAME.toml in --experiments)")->required();
  cmd->add_flag("--quick", args->quick,
                "A few seconds' size of the experiment (its [quick] table)");
  cmd->add_option("--seeds", args->seeds,
                  "Seeds per configuration, from --first-seed on (default: the file's)");
  cmd->add_option("--first-seed", args->first_seed,
                  "The first seed: 0 (the default) for the tuning seeds, 100 for the held-out "
                  "seeds that no default is tuned on");
  cmd->add_option("--jobs", args->jobs, "Trials at a time (default: the file's, else all cores)");
  cmd->add_option("--algos", args->algos, "Only these of its algorithms (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--envs", args->envs, "Only these of its environments (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--variants", args->variants, "Only these of its variants (comma-separated)")
      ->delimiter(',');
  cmd->add_option("--out", args->out,
                  "Output directory (default: results/NAME, quick: results/NAME-quick; with "
                  "--first-seed S: results/NAME-seeds-S)");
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
  cmd->add_option("--merge-algos", args->merge_algos,
                  "Take only these algorithms' groups from the --merge files (comma-separated): "
                  "the others' settings have changed since")
      ->delimiter(',')
      ->needs("--merge");
  cmd->footer(fmt::format(
      "Trials run as separate `hdrl train` processes under DIR/trials/, each writing a "
      "checkpoint every {0} episodes. A rerun skips the finished ones and continues the "
      "unfinished ones from their checkpoints, so an interrupted experiment loses at most the "
      "last {0} episodes of a trial.",
      kTrialCheckpointEvery));
  cmd->callback([args] { run(*args); });
}

}  // namespace hdrl::cli

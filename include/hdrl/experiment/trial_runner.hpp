#pragma once

// Runs an experiment's pending trials, each as an `hdrl train` child process with its output
// in its own directory, some at a time, and reports their progress to whoever displays it.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "hdrl/experiment/experiment_spec.hpp"
#include "hdrl/experiment/run_progress.hpp"

namespace hdrl {

struct TrialEvents {
  // After each trial: its exit code (0: finished), its time, and the run's state just after.
  std::function<void(const Trial& trial, int exit_code, double seconds, const RunStatus& status)>
      finished;
  std::function<void(const RunStatus& status)> tick;  // about four times a second, if set
};

// Each trial saves a checkpoint every so many episodes, from which a later sitting continues it.
inline constexpr int kTrialCheckpointEvery = 100;

// Runs `program` (the hdrl command) with each trial's train_arguments() and --out its
// directory below `out`, `jobs` at a time, having recorded its identity there (resume.hpp); or,
// for a trial with a checkpoint from the same arguments, `train --resume` its directory.
// `finished_before` are the experiment's trials already finished in `out`: they count among the
// done, and the times their summaries record feed the forecast from the start. Throws
// hdrl::Error naming each failed trial's log and its last line, once all have ended.
void run_trials(const std::filesystem::path& program, const std::vector<Trial>& pending,
                const std::vector<Trial>& finished_before, int jobs,
                const std::filesystem::path& out, const TrialEvents& events);

}  // namespace hdrl

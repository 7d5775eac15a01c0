#include "hdrl/experiment/trial_runner.hpp"

#include <fmt/format.h>

#include <fstream>
#include <string>

#include "hdrl/error.hpp"
#include "hdrl/experiment/child_processes.hpp"
#include "hdrl/experiment/resume.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using Clock = RunProgress::Clock;

std::string last_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

void run_trials(const fs::path& program, const std::vector<Trial>& pending,
                const std::vector<Trial>& finished_before, int jobs, const fs::path& out,
                const TrialEvents& events) {
  std::vector<ChildCommand> commands;
  for (const Trial& trial : pending) {
    const fs::path directory = out / trial.directory();
    // Trials are deterministic, so one continued from its checkpoint, or started over, ends as
    // it would have.
    std::vector<std::string> arguments{"train", "--resume", directory.string()};
    const bool resumed = has_resumable_checkpoint(out, trial);
    if (!resumed) {
      write_trial_identity(out, trial);
      arguments = trial.train_arguments();
      arguments.insert(arguments.end(),
                       {"--out", directory.string(), "--overwrite", "--checkpoint-every",
                        std::to_string(kTrialCheckpointEvery)});
    }
    // A resumed trial's log goes on after its earlier sittings', which say how it got there.
    commands.push_back({program, arguments, directory / "log.txt", resumed});
  }
  RunProgress progress(pending, finished_before.size(), jobs, Clock::now());
  for (const Trial& trial : finished_before) {
    if (const auto seconds = recorded_wall_seconds(out, trial)) {
      progress.finished_earlier(trial, *seconds);
    }
  }
  std::vector<std::string> failures;
  const ChildEvents child_events{
      .started = [&](std::size_t index) { progress.started(index, Clock::now()); },
      .finished =
          [&](std::size_t index, int exit_code, double seconds) {
            // A resumed trial's sitting is only the end of its run; its summary has the whole.
            const bool resumed = commands[index].append_to_log;
            progress.finished(index, exit_code,
                              resumed ? recorded_wall_seconds(out, pending[index]) : seconds);
            if (events.finished) {
              events.finished(pending[index], exit_code, seconds, progress.status(Clock::now()));
            }
            if (exit_code != 0) {
              failures.push_back(fmt::format("{}: {}", commands[index].log.string(),
                                             last_line(commands[index].log)));
            }
          },
      .tick = events.tick
                  ? std::function<void()>([&] { events.tick(progress.status(Clock::now())); })
                  : std::function<void()>(),
  };
  run_children(commands, jobs, child_events);
  if (!failures.empty()) {
    throw Error(
        fmt::format("{} of {} trials failed (finished ones are kept; a rerun retries "
                    "the rest):\n  {}",
                    failures.size(), pending.size(), fmt::join(failures, "\n  ")));
  }
}

}  // namespace hdrl

#pragma once

// An experiment's output directory across sittings. Each trial's directory records the
// arguments it runs with (trial.json) before it starts, and the run records its config in its
// checkpoint and, once it has finished, its summary.json. A trial's settings are its arguments
// but for the --set pairs, and the config this build makes of them (preset, task defaults, sets):
// a rerun skips the trials that finished with the same settings, continues those that have a
// checkpoint with them, starts the others over, and refuses a directory whose finished trials
// were run with other ones. So a key pinned at the value it had is the same trial, and a default
// changed since a trial ran makes it another.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "hdrl/experiment/experiment_spec.hpp"

namespace hdrl {

// The trials of `trials` that have not finished in `out`, in their order. Throws hdrl::Error
// for a finished trial that was run with other settings, naming the first key that differs.
std::vector<Trial> pending_trials(const std::vector<Trial>& trials,
                                  const std::filesystem::path& out);
// The others: the trials of `trials` not among `pending`, pending_trials' answer for them.
std::vector<Trial> finished_trials(const std::vector<Trial>& trials,
                                   const std::vector<Trial>& pending);

// Whether `trial`'s directory below `out` holds a whole checkpoint of an unfinished run with the
// trial's settings, from which `hdrl train --resume` continues it. Call it before
// write_trial_identity.
bool has_resumable_checkpoint(const std::filesystem::path& out, const Trial& trial);

// The time a finished trial's whole run took, over all its sittings, as its summary.json records
// it; nothing if it records none.
std::optional<double> recorded_wall_seconds(const std::filesystem::path& out, const Trial& trial);

// Records, before it runs, the arguments of `trial` in its directory below `out`.
void write_trial_identity(const std::filesystem::path& out, const Trial& trial);

// The trials of the configurations none of whose trials is pending: a configuration with
// some seeds unfinished is left out whole, so that no mean is over fewer seeds than it says.
struct FinishedConfigurations {
  std::vector<Trial> trials;
  std::size_t finished = 0;  // configurations
  std::size_t total = 0;
};
FinishedConfigurations finished_configurations(const std::vector<Trial>& trials,
                                               const std::vector<Trial>& pending);

}  // namespace hdrl

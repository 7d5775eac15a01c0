#include "hdrl/experiment/resume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "hdrl/error.hpp"
#include "hdrl/run/training_checkpoint.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

nlohmann::json identity_of(const Trial& trial) { return {{"arguments", trial.train_arguments()}}; }

// The identity recorded in the trial's directory: a discarded value if it is missing or unreadable.
nlohmann::json recorded_identity(const fs::path& directory) {
  std::ifstream in(directory / "trial.json");
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

bool has_finished(const fs::path& out, const Trial& trial) {
  const fs::path directory = out / trial.directory();
  if (!fs::exists(directory / "summary.json")) return false;
  // A finished run whose settings cannot be read is refused as well: taking it as this trial
  // could put another run's results into the aggregate. (A failed parse gives a discarded value,
  // which compares neither equal nor unequal to anything, so it is tested for first.)
  const nlohmann::json identity = recorded_identity(directory);
  if (identity.is_discarded()) {
    throw Error(fmt::format(
        "'{}' holds a finished trial run whose trial.json is missing or unreadable, so its "
        "settings are unknown: choose another --out, or delete that directory to run it again",
        directory.string()));
  }
  if (identity != identity_of(trial)) {
    throw Error(fmt::format(
        "'{}' holds a finished trial run with other settings than this experiment's: choose "
        "another --out, or delete that directory to run it again",
        directory.string()));
  }
  return true;
}

}  // namespace

std::vector<Trial> pending_trials(const std::vector<Trial>& trials, const fs::path& out) {
  std::vector<Trial> pending;
  std::copy_if(trials.begin(), trials.end(), std::back_inserter(pending),
               [&](const Trial& trial) { return !has_finished(out, trial); });
  return pending;
}

bool has_resumable_checkpoint(const fs::path& out, const Trial& trial) {
  const fs::path directory = out / trial.directory();
  if (!is_resumable_checkpoint(directory / kCheckpointFileName)) return false;
  const nlohmann::json identity = recorded_identity(directory);
  return !identity.is_discarded() && identity == identity_of(trial);
}

void write_trial_identity(const fs::path& out, const Trial& trial) {
  const fs::path directory = out / trial.directory();
  fs::create_directories(directory);
  std::ofstream file(directory / "trial.json", std::ios::trunc);
  file << identity_of(trial).dump(2) << '\n';
  if (!file) throw Error(fmt::format("cannot write '{}'", (directory / "trial.json").string()));
}

FinishedConfigurations finished_configurations(const std::vector<Trial>& trials,
                                               const std::vector<Trial>& pending) {
  auto configuration = [](const Trial& trial) {
    return std::tuple(trial.variant, trial.algo, trial.env);
  };
  std::set<std::tuple<std::string, std::string, std::string>> unfinished;
  std::set<std::tuple<std::string, std::string, std::string>> all;
  for (const Trial& trial : pending) unfinished.insert(configuration(trial));
  for (const Trial& trial : trials) all.insert(configuration(trial));
  FinishedConfigurations finished{
      .trials = {}, .finished = all.size() - unfinished.size(), .total = all.size()};
  std::copy_if(trials.begin(), trials.end(), std::back_inserter(finished.trials),
               [&](const Trial& trial) { return !unfinished.contains(configuration(trial)); });
  return finished;
}

}  // namespace hdrl

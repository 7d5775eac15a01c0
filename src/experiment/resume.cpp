#include "hdrl/experiment/resume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <tuple>

#include "hdrl/error.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/training_checkpoint.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

nlohmann::json identity_of(const Trial& trial) { return {{"arguments", trial.train_arguments()}}; }

// The arguments recorded in the trial's directory; nothing if trial.json is missing, unreadable
// or holds no list of strings.
std::optional<std::vector<std::string>> recorded_arguments(const fs::path& directory) {
  std::ifstream in(directory / "trial.json");
  const nlohmann::json identity = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  // A failed parse gives a discarded value, which compares neither equal nor unequal to
  // anything, so it is tested for first.
  if (identity.is_discarded() || !identity.contains("arguments")) return std::nullopt;
  try {
    return identity.at("arguments").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// Whether a run started with `arguments` is the trial's, but for the --set pairs: their effect is
// in the config the run records, compared apart.
bool are_arguments_of(const std::vector<std::string>& arguments, const Trial& trial) {
  auto but_sets = [](const std::vector<std::string>& all) {
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (all[i] == "--set") {
        ++i;
      } else {
        kept.push_back(all[i]);
      }
    }
    return kept;
  };
  return but_sets(arguments) == but_sets(trial.train_arguments());
}

// The config this build runs the trial with.
Config config_of(const Trial& trial) {
  return training_config(trial.algo, trial.env, {}, trial.sets);
}

// A finished run's summary.json; a discarded value if it is missing or unreadable.
nlohmann::json read_summary(const fs::path& directory) {
  std::ifstream in(directory / "summary.json");
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// The config a finished run records in its summary.json; throws hdrl::Error if it has none that
// this build reads.
Config recorded_config(const fs::path& directory) {
  const nlohmann::json summary = read_summary(directory);
  if (summary.is_discarded() || !summary.contains("config")) {
    throw Error("its summary.json records no config");
  }
  return config_from_json(summary.at("config"));
}

// The first key whose value differs, as "key = recorded where this experiment's trial has
// expected"; empty if none does.
std::string first_difference(const Config& recorded, const Config& expected) {
  const nlohmann::json was = to_json(recorded);
  const nlohmann::json is = to_json(expected);
  for (const auto& item : is.items()) {
    if (was.at(item.key()) != item.value()) {
      return fmt::format("{} = {} where this experiment's trial has {}", item.key(),
                         was.at(item.key()).dump(), item.value().dump());
    }
  }
  return "";
}

// A finished run is the trial if it ran with the same arguments but for the --set pairs, and
// with the config this build gives the trial: a key pinned at its default then names the same
// trial, and a default changed since a run finished names another.
bool has_finished(const fs::path& out, const Trial& trial) {
  const fs::path directory = out / trial.directory();
  if (!fs::exists(directory / "summary.json")) return false;
  auto refuse = [&](const std::string& why) {
    return Error(fmt::format(
        "'{}' holds a finished trial run {}: choose another --out, or delete that directory to "
        "run it again",
        directory.string(), why));
  };
  // A finished run whose settings cannot be read is refused as well: taking it as this trial
  // could put another run's results into the aggregate.
  const auto arguments = recorded_arguments(directory);
  if (!arguments) {
    throw refuse("whose trial.json is missing or unreadable, so its settings are unknown");
  }
  if (!are_arguments_of(*arguments, trial)) {
    throw refuse("with other settings than this experiment's");
  }
  Config recorded;
  try {
    recorded = recorded_config(directory);
  } catch (const Error& e) {
    throw refuse(fmt::format("whose settings are unknown ({})", e.what()));
  }
  const Config expected = config_of(trial);
  if (recorded != expected) {
    throw refuse(
        fmt::format("with other settings than this experiment's ({}; a default may have "
                    "changed since it ran)",
                    first_difference(recorded, expected)));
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

std::vector<Trial> finished_trials(const std::vector<Trial>& trials,
                                   const std::vector<Trial>& pending) {
  std::set<fs::path> unfinished;
  for (const Trial& trial : pending) unfinished.insert(trial.directory());
  std::vector<Trial> finished;
  std::copy_if(trials.begin(), trials.end(), std::back_inserter(finished),
               [&](const Trial& trial) { return !unfinished.contains(trial.directory()); });
  return finished;
}

std::optional<double> recorded_wall_seconds(const fs::path& out, const Trial& trial) {
  const nlohmann::json summary = read_summary(out / trial.directory());
  if (summary.is_discarded() || !summary.contains("wall_seconds") ||
      !summary["wall_seconds"].is_number()) {
    return std::nullopt;
  }
  return summary["wall_seconds"].get<double>();
}

bool has_resumable_checkpoint(const fs::path& out, const Trial& trial) {
  const fs::path directory = out / trial.directory();
  const auto arguments = recorded_arguments(directory);
  if (!arguments || !are_arguments_of(*arguments, trial)) return false;
  const auto run = resumable_run(directory / kCheckpointFileName);
  if (!run) return false;
  // A run begun with other defaults starts over rather than finish with them.
  try {
    return config_from_json(run->at("config")) == config_of(trial);
  } catch (const Error&) {
    return false;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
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

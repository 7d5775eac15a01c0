#pragma once

// What `hdrl train` leaves in an experiment trial's directory, written without training: the
// config it records, its summary.json once finished, and a checkpoint of an unfinished run.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hdrl/experiment/experiment_spec.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/training_checkpoint.hpp"
#include "scripted_run.hpp"

namespace hdrl::testing {

// The config a run of the trial records, as this build makes it.
inline nlohmann::json recorded_config_of(const Trial& trial) {
  return to_json(training_config(trial.algo, trial.env, {}, trial.sets));
}

// A summary.json of a run that finished with `config`.
inline void write_summary(const std::filesystem::path& directory, const nlohmann::json& config) {
  std::ofstream(directory / "summary.json") << nlohmann::json{{"config", config}}.dump();
}

// A checkpoint of a run with `config`, saved between two episodes (or at its end).
inline void write_checkpoint(const std::filesystem::path& directory, const nlohmann::json& config,
                             bool finished = false) {
  ScriptedEnv env(2);
  ScriptedAgent agent;
  env.reset(0);
  save_training_checkpoint(directory / kCheckpointFileName, {{"config", config}}, finished, {},
                           agent, env, nullptr);
}

}  // namespace hdrl::testing

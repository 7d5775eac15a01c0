#pragma once

// An experiment's results across its trials: per group (variant, algorithm, environment) the
// spread over seeds of every metric, and the 20-episode moving average's learning curve.
// Written as DIR/aggregate.csv (one row per group and metric), DIR/aggregate.json (the same,
// with per-seed values and the experiment's description) and DIR/curves.csv.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "hdrl/experiment/experiment_spec.hpp"

namespace hdrl {

// One finished trial, as read back from its episodes.csv and summary.json.
struct TrialResult {
  Trial trial;
  std::vector<double> returns{};
  std::vector<double> wall_seconds{};  // since the trial began, at each episode's end
  nlohmann::json summary{};
};

// Throws hdrl::Error naming the file (and line) that is missing or malformed.
TrialResult read_trial_result(const std::filesystem::path& experiment_directory,
                              const Trial& trial);

// The paper's learning-curve smoothing: the mean of the last (up to) 20 returns at each episode.
std::vector<double> moving_average_curve(const std::vector<double>& returns);

// The experiment's configurations, {variant, algo, env} each once, in the order of its trials.
nlohmann::json configurations(const ExperimentSpec& spec);
bool is_group_of(const nlohmann::json& group, const nlohmann::json& configuration);
// The configurations that none of `groups` (an aggregate's "groups") is of.
nlohmann::json left_out(const ExperimentSpec& spec, const nlohmann::json& groups);

// "left_out" lists the experiment's configurations that `results` has no trial of.
nlohmann::json aggregate(const ExperimentSpec& spec, const std::vector<TrialResult>& results,
                         bool quick);

// Writes `aggregate` as aggregate.json and aggregate.csv, and the learning curves of `results`
// as curves.csv, into `directory`, each through a temporary file so that a reader never sees
// half of one.
void write_aggregate(const nlohmann::json& aggregate, const ExperimentSpec& spec,
                     const std::vector<TrialResult>& results,
                     const std::filesystem::path& directory);

}  // namespace hdrl

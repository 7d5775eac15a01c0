#pragma once

// An experiment's results across its trials: per group (variant, algorithm, environment) the
// spread over seeds of every metric, and the 20-episode moving average's learning curve.
// Written as DIR/aggregate.csv (one row per group and metric), DIR/aggregate.json (the same,
// with per-seed values and the experiment's description) and DIR/curves.csv.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hdrl/experiment/experiment_spec.hpp"
#include "hdrl/experiment/statistics.hpp"

namespace hdrl {

// One finished trial, as read back from its episodes.csv and summary.json.
struct TrialResult {
  Trial trial;
  std::vector<double> returns{};
  std::vector<double> wall_seconds{};  // since the trial began, at each episode's end
  // Each episode's furthest state, when the environment reports it; else empty.
  std::vector<double> furthest_states{};
  nlohmann::json summary{};
};

// The trials that differ only in their seed.
struct Configuration {
  std::string variant;
  std::string algo;
  std::string env;

  friend bool operator==(const Configuration&, const Configuration&) = default;
};

// "VARIANT ALGO on ENV", the default variant unnamed: a configuration in messages.
std::string name_of(const Configuration& configuration);

// One metric of a group: its spread over the seeds, and its value for each (in the order of
// the group's seeds; a seed without a value, such as an unsolved run's solved episode, is
// left out).
struct MetricSummary {
  Spread spread;
  std::vector<double> values;

  friend bool operator==(const MetricSummary&, const MetricSummary&) = default;
};

struct GroupSummary {
  std::string variant;
  std::optional<double> value;  // the variant's value of the swept quantity, if it has one
  std::string algo;
  std::string env;
  std::vector<std::uint64_t> seeds;
  std::map<std::string, MetricSummary> metrics;  // by name, in the order they are written

  Configuration configuration() const { return {variant, algo, env}; }
  friend bool operator==(const GroupSummary&, const GroupSummary&) = default;
};

// The experiment's description and sizes, then its groups. algos, envs and left_out are
// empty in the aggregates of versions of hdrl older than --algos, --envs and --finished-only.
struct Aggregate {
  std::string experiment;
  std::string description;
  bool quick = false;
  int seeds = 0;
  int first_seed = 0;  // absent, so 0, in the aggregates of hdrl before --first-seed
  std::optional<long long> episodes;
  std::optional<long long> steps;
  std::optional<SolveRule> solve;
  std::string variable;
  std::string baseline;
  std::vector<std::string> plots;
  std::vector<std::string> algos;
  std::vector<std::string> envs;
  std::vector<GroupSummary> groups;
  std::vector<Configuration> left_out;  // the experiment's configurations that no group is of

  friend bool operator==(const Aggregate&, const Aggregate&) = default;
};

// Throws hdrl::Error naming the file (and line) that is missing or malformed.
TrialResult read_trial_result(const std::filesystem::path& experiment_directory,
                              const Trial& trial);

// The paper's learning-curve smoothing: the mean of the last (up to) 20 returns at each episode.
std::vector<double> moving_average_curve(const std::vector<double>& returns);

// The experiment's configurations, each once, in the order of its trials.
std::vector<Configuration> configurations(const ExperimentSpec& spec);
// The configurations that none of `groups` is of.
std::vector<Configuration> left_out(const ExperimentSpec& spec,
                                    const std::vector<GroupSummary>& groups);

Aggregate aggregate(const ExperimentSpec& spec, const std::vector<TrialResult>& results,
                    bool quick);

// Writes `aggregate` as aggregate.json and aggregate.csv, and the learning curves of `results`
// as curves.csv, into `directory`, each through a temporary file so that a reader never sees
// half of one.
void write_aggregate(const Aggregate& aggregate, const ExperimentSpec& spec,
                     const std::vector<TrialResult>& results,
                     const std::filesystem::path& directory);

}  // namespace hdrl

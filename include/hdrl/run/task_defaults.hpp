#pragma once

// Per-task hyperparameters, as rl-zoo keeps a file per environment: each entry is a --set
// assignment with the measurement behind it (docs/REPRODUCTION.md has the runs).

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"

namespace hdrl {

struct TaskDefault {
  std::string_view assignment;  // "key=value"
  std::string_view why;
  // The algorithms it is for: a whole family's, or those named.
  std::variant<AlgorithmFamily, std::vector<std::string_view>> algorithms;

  bool applies_to(const Algorithm& algorithm) const;
};

// The defaults of the task registered as env_name (exact name, or "Chain-N" for every chain).
const std::vector<TaskDefault>& task_defaults(std::string_view env_name);
// Those of them that are for `algorithm`, in the order they are applied; throws hdrl::Error for
// an unknown algorithm.
std::vector<TaskDefault> task_defaults_for(std::string_view env_name, std::string_view algorithm);
void apply_task_defaults(Config& config, std::string_view env_name, std::string_view algorithm);

// The config a training run of `algorithm` on `env_name` runs with: the algorithm's preset, the
// task's defaults, a TOML file's keys (none if config_file is empty) and the --set assignments,
// in that order, validated. Throws hdrl::Error naming what is wrong.
Config training_config(std::string_view algorithm, std::string_view env_name,
                       const std::filesystem::path& config_file,
                       std::span<const std::string> assignments);

}  // namespace hdrl

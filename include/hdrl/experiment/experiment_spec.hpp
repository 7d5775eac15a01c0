#pragma once

// An experiment (one table or figure of the paper) as a grid of independent training trials:
// variants x algorithms x environments x seeds, read from experiments/NAME.toml. Each trial is
// one `hdrl train` run; the spec knows nothing of how trials are run or aggregated.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hdrl/run/evaluation.hpp"
#include "hdrl/run/solve_rule.hpp"

namespace hdrl {

// A named set of config overrides (--set key=value), optionally for some algorithms only.
struct Variant {
  std::string name;
  // A TOML config file for each environment, read as `hdrl train --config` reads it, before the
  // experiment's and the variant's sets: its path, with "{task}" standing for the environment's
  // name less a family's size (Chain-20: Chain). Its keys go into the trial's arguments as sets,
  // so that a trial is identified by the settings themselves.
  std::optional<std::filesystem::path> config{};
  std::vector<std::string> sets{};
  std::vector<std::string> algos{};  // empty: every algorithm of the experiment
  std::optional<double> value{};     // the swept quantity's value, for plots against it
};

struct Trial {
  std::string variant;
  std::string algo;
  std::string env;
  std::uint64_t seed = 0;
  std::vector<std::string> sets{};
  std::optional<long long> episodes;
  std::optional<long long> steps;
  std::optional<SolveRule> solve;
  std::optional<EvaluationPlan> evaluation{};

  // trials/VARIANT/ALGO/ENV/seed-S below the experiment's output directory.
  std::filesystem::path directory() const;
  // The `hdrl train` arguments that run it, without --out.
  std::vector<std::string> train_arguments() const;
};

struct ExperimentSpec {
  std::string name;
  std::string description;
  // Config overrides of every trial, before its variant's: what the experiment holds fixed.
  std::vector<std::string> sets;
  std::vector<std::string> algos;
  std::vector<std::string> envs;
  std::optional<long long> episodes;
  std::optional<long long> steps;
  int seeds = 5;
  // Seeds first_seed .. first_seed + seeds - 1: 0 tunes, 100 gives the held-out seeds.
  int first_seed = 0;
  std::optional<int> jobs;  // the experiment's own default parallelism (timing runs)
  std::optional<SolveRule> solve;
  // Greedy evaluation during every trial (hdrl train --eval-every, --eval-episodes).
  std::optional<EvaluationPlan> evaluation{};
  std::vector<Variant> variants;  // never empty: a spec without variants gets "default"
  std::string baseline;           // variant that speed-ups are taken against ("" = none)
  std::string variable;           // what Variant::value is, for axis labels ("" = none)
  std::vector<std::string> plots;

  std::vector<Trial> trials() const;
};

// Reads DIRECTORY/NAME.toml; with quick, its [quick] table overrides the sizes. Throws
// hdrl::Error naming the file, line and key for anything malformed, unknown or out of range.
ExperimentSpec load_experiment(const std::filesystem::path& directory, const std::string& name,
                               bool quick);
// Keeps only the named algorithms, environments and variants (an empty list keeps them all), in
// the spec's order: part of an experiment, e.g. without its most expensive baselines, or one
// variant added to results aggregated before it. Throws hdrl::Error for a name the experiment
// does not have.
void keep_only(ExperimentSpec& spec, const std::vector<std::string>& algos,
               const std::vector<std::string>& envs, const std::vector<std::string>& variants = {});
// The names of DIRECTORY/*.toml, sorted.
std::vector<std::string> experiment_names(const std::filesystem::path& directory);

}  // namespace hdrl

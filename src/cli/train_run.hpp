#pragma once

// A `hdrl train` run as its arguments define it. A checkpoint's header records them with the
// config they built, so that the run resumes, and its agent is rebuilt, from the checkpoint alone.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hdrl/agent.hpp"
#include "hdrl/config.hpp"
#include "hdrl/env.hpp"
#include "hdrl/run/recorded_training.hpp"
#include "hdrl/run/training_checkpoint.hpp"

namespace hdrl::cli {

struct TrainArgs {
  std::string algo;
  std::string env;
  std::optional<long long> episodes;
  std::optional<long long> steps;
  std::uint64_t seed = 0;
  std::string out;
  std::string config_file;
  std::vector<std::string> sets;
  std::vector<std::string> env_opts;
  std::optional<double> solve_return;
  long long solve_count = 0;
  std::optional<long long> eval_every;
  int eval_episodes = 10;
  std::optional<long long> checkpoint_every;
  std::string init_from;  // a run whose agent this one starts from
  bool overwrite = false;
};

// What a checkpoint records of a run: the arguments that shape its future (not --out, which is
// where the checkpoint lies, nor --config and --set, which `config` holds) and its config.
nlohmann::json describe_run(const TrainArgs& args, const Config& config);

// A run as describe_run recorded it.
struct DescribedRun {
  TrainArgs args;
  Config config;
};
// Throws hdrl::Error, naming `source`, for a description that lacks a field or has a wrong one.
DescribedRun read_run_description(const nlohmann::json& description, const std::string& source);

// A run's checkpoint, read and checked but not loaded into an agent, and the run it describes.
struct SavedRun {
  DescribedRun run;
  TrainingCheckpoint checkpoint;
};
// `directory` is a run's --out. Throws hdrl::Error naming the problem: no checkpoint, a bad file,
// a malformed description.
SavedRun read_saved_run(const std::filesystem::path& directory);

// The agent a run's checkpoint saved, made as the run made it and loaded; its environment too.
struct TrainedRun {
  DescribedRun run;
  TrainingCheckpoint checkpoint;
  EnvOptions env_options;  // run.args.env_opts, parsed
  std::unique_ptr<Env> env;
  std::unique_ptr<Agent> agent;
};
// Throws hdrl::Error as read_saved_run does, and for an agent of another algorithm or shape; no
// half-loaded agent ever leaves it.
TrainedRun load_trained_run(const std::filesystem::path& directory);

}  // namespace hdrl::cli

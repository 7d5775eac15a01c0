#pragma once

// A training run as a checkpoint file: everything that decides its future, saved between two
// episodes (or at the run's end), so that the run resumes exactly or its agent is used later.
//
// The header says what the run is, in JSON: the caller's description of it (for `hdrl train`,
// its arguments and config), whether the run has finished, its totals, and the instruction sets
// of the build that wrote it (another build's kernels round differently, so a run resumed there
// goes on, but not bit for bit). The body holds the run's progress, the agent's state and the
// environments' generators.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"
#include "hdrl/run/checkpoint_file.hpp"
#include "hdrl/run/recorded_training.hpp"
#include "hdrl/run/run_recorder.hpp"

namespace hdrl {

struct TrainingCheckpoint {
  std::string source;                             // "checkpoint 'PATH'", for messages
  nlohmann::json run;                             // the caller's description of the run
  bool finished = false;                          // false: saved between two episodes, to resume
  std::string build;                              // the writer's instruction sets
  std::uint32_t format_version = kFormatVersion;  // the layout of the bytes below
  RunState progress{};
  std::string agent{};                   // Agent::save's bytes
  std::string environment{};             // the training environment's generator
  std::string evaluation_environment{};  // the evaluation environment's, once it has one
};

// The HDC kernel path in use and the instruction sets of the rest of the build, e.g.
// "kernels: avx512; elsewhere SSE, SSE2".
std::string build_instruction_sets();

// Writes `path` atomically (checkpoint_file.hpp). evaluation_env: the run's evaluation
// environment, if it has one. Throws hdrl::Error if the file cannot be written.
void save_training_checkpoint(const std::filesystem::path& path, const nlohmann::json& run,
                              bool finished, const RunState& progress, const Agent& agent, Env& env,
                              Env* evaluation_env);
// What save_training_checkpoint writes, before it is written.
CheckpointContents training_checkpoint_contents(const nlohmann::json& run, bool finished,
                                                const RunState& progress, const Agent& agent,
                                                Env& env, Env* evaluation_env);

// Throws hdrl::Error naming what is wrong with the file (checkpoint_file.hpp) or its contents.
TrainingCheckpoint read_training_checkpoint(const std::filesystem::path& path);
// The same for a file's contents; `source` names them in messages.
TrainingCheckpoint parse_training_checkpoint(const CheckpointContents& contents,
                                             const std::string& source);

// The caller's description of the run that `path` holds, if it is a whole checkpoint of a run
// that has not finished (one to resume); nothing otherwise.
std::optional<nlohmann::json> resumable_run(const std::filesystem::path& path);

// Restores an agent made with the run's algorithm, config, sizes and seed. Throws hdrl::Error
// for state of another shape; the agent is then half-loaded and must be discarded.
void restore_agent(const TrainingCheckpoint& checkpoint, Agent& agent);

// Brings environments made as the run's were to where the run left them between two episodes:
// what the run's seeded first reset made of each (DeepSea's sea, say), then its generator. The
// evaluation environment only once the run has evaluated. Throws hdrl::Error for an environment
// of another kind (one with a generator where the saved one had none, or the other way round).
void restore_environments(const TrainingCheckpoint& checkpoint, std::uint64_t seed, Env& env,
                          Env* evaluation_env);

}  // namespace hdrl

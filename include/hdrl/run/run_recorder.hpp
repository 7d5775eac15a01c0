#pragma once

// A run's files: DIR/episodes.csv, one row per finished episode, written and flushed as it
// finishes (a killed run keeps every episode it finished), and DIR/summary.json at the end,
// written to a temporary file first so that a reader never sees half of it. episodes.csv has the
// columns of kEpisodesHeader, and a last column furthest_state when the environment reports one
// (the first episode tells: until it finishes, the file holds kEpisodesHeader alone). A run
// that evaluates its policy writes DIR/evaluations.csv as well, a row per evaluation. A run
// directory may hold DIR/checkpoint.hdrl too, which an overwrite removes with the rest.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "hdrl/run/evaluation.hpp"
#include "hdrl/run/train_loop.hpp"

namespace hdrl {

class RunRecorder {
 public:
  // Throws hdrl::Error if DIR already holds a run and overwrite is false, or cannot be written.
  RunRecorder(const std::filesystem::path& directory, bool overwrite);
  // Continues the run in DIR where its checkpoint left it: its first `episodes` episodes and
  // `evaluations` evaluations are kept, any rows written after the checkpoint dropped (a killed
  // run may have gone on past it), and the next ones appended. Throws hdrl::Error if DIR holds
  // fewer rows than that, or cannot be rewritten.
  static RunRecorder continuing(const std::filesystem::path& directory, long long episodes,
                                long long evaluations);

  // Throws hdrl::Error if the episode reports furthest_state and the first did not, or the
  // other way round, or if the file cannot be written.
  void record(const EpisodeRecord& episode);
  // Throws hdrl::Error if the file cannot be written.
  void record(const EvaluationRecord& evaluation);
  void write_summary(const nlohmann::json& summary) const;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  explicit RunRecorder(std::filesystem::path directory) : directory_(std::move(directory)) {}
  void start_episodes(std::string_view header);
  void check_written() const;

  std::filesystem::path directory_;
  std::ofstream episodes_;
  std::ofstream evaluations_;                  // opened by the first evaluation
  std::optional<bool> furthest_state_column_;  // decided by the first episode
};

// The fields every summary.json shares: who ran where, and the run's totals.
nlohmann::json run_summary(const std::string& who_key, const std::string& who,
                           const std::string& env, const EnvOptions& env_options,
                           std::uint64_t seed, const RunTotals& totals);

// Where `hdrl train` saves the run's state (training_checkpoint.hpp): part of the run it records.
inline constexpr const char* kCheckpointFileName = "checkpoint.hdrl";
inline constexpr const char* kEpisodesHeader = "episode,return,length,total_steps,wall_seconds";
inline constexpr const char* kFurthestStateColumn = "furthest_state";
inline constexpr const char* kEvaluationsHeader =
    "total_steps,episodes,mean_return,min_return,max_return";

}  // namespace hdrl

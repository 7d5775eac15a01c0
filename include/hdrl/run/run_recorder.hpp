#pragma once

// A run's files: DIR/episodes.csv, one row per finished episode, written and flushed as it
// finishes (a killed run keeps every episode it finished), and DIR/summary.json at the end,
// written to a temporary file first so that a reader never sees half of it.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "hdrl/run/train_loop.hpp"

namespace hdrl {

class RunRecorder {
 public:
  // Throws hdrl::Error if DIR already holds a run and overwrite is false, or cannot be written.
  RunRecorder(const std::filesystem::path& directory, bool overwrite);

  void record(const EpisodeRecord& episode);
  void write_summary(const nlohmann::json& summary) const;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
  std::ofstream episodes_;
};

// The fields every summary.json shares: who ran where, and the run's totals.
nlohmann::json run_summary(const std::string& who_key, const std::string& who,
                           const std::string& env, const EnvOptions& env_options,
                           std::uint64_t seed, const RunTotals& totals);

inline constexpr const char* kEpisodesHeader = "episode,return,length,total_steps,wall_seconds";

}  // namespace hdrl

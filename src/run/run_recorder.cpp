#include "hdrl/run/run_recorder.hpp"

#include <fmt/format.h>

#include "hdrl/error.hpp"

namespace hdrl {

namespace fs = std::filesystem;

RunRecorder::RunRecorder(const fs::path& directory, bool overwrite) : directory_(directory) {
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error || !fs::is_directory(directory_)) {
    throw Error(fmt::format("cannot create output directory '{}'", directory_.string()));
  }
  for (const char* name :
       {"episodes.csv", "evaluations.csv", "summary.json", kCheckpointFileName}) {
    if (!overwrite && fs::exists(directory_ / name)) {
      throw Error(
          fmt::format("'{}' already holds a run ({}): choose another --out or pass "
                      "--overwrite",
                      directory_.string(), name));
    }
  }
  // An overwritten run's evaluations and checkpoint must not outlive it.
  fs::remove(directory_ / "evaluations.csv", error);
  fs::remove(directory_ / kCheckpointFileName, error);
  start_episodes(kEpisodesHeader);
}

// Truncates episodes.csv to `header`: it is only called before the first episode is written.
void RunRecorder::start_episodes(std::string_view header) {
  if (episodes_.is_open()) episodes_.close();
  episodes_.open(directory_ / "episodes.csv", std::ios::trunc);
  if (!episodes_) {
    throw Error(fmt::format("cannot write '{}'", (directory_ / "episodes.csv").string()));
  }
  episodes_ << header << '\n' << std::flush;
  check_written();
}

namespace {

// Keeps the header and the first `rows` rows of the CSV file at `path` (written to a temporary
// file and renamed, so a kill leaves the file whole); returns the header.
std::string keep_rows(const fs::path& path, long long rows) {
  std::ifstream in(path);
  std::string header;
  if (!in || !std::getline(in, header)) {
    throw Error(fmt::format("cannot resume: '{}' is missing or empty", path.string()));
  }
  std::string kept = header + '\n';
  std::string line;
  long long count = 0;
  while (count < rows && std::getline(in, line)) {
    if (in.eof()) break;  // a row without its newline: torn by a kill, not kept
    kept += line + '\n';
    ++count;
  }
  if (count < rows) {
    throw Error(fmt::format("cannot resume: '{}' holds {} whole rows, the checkpoint counts {}",
                            path.string(), count, rows));
  }
  const fs::path temporary = fs::path(path) += ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << kept;
    if (!out) throw Error(fmt::format("cannot write '{}'", temporary.string()));
  }
  fs::rename(temporary, path);
  return header;
}

}  // namespace

RunRecorder RunRecorder::continuing(const fs::path& directory, long long episodes,
                                    long long evaluations) {
  RunRecorder recorder(directory);
  const fs::path episodes_path = directory / "episodes.csv";
  const std::string header = keep_rows(episodes_path, episodes);
  if (episodes > 0) {
    recorder.furthest_state_column_ = header.ends_with(std::string(",") + kFurthestStateColumn);
  }
  recorder.episodes_.open(episodes_path, std::ios::app);
  recorder.check_written();
  if (evaluations > 0) {
    const fs::path evaluations_path = directory / "evaluations.csv";
    keep_rows(evaluations_path, evaluations);
    recorder.evaluations_.open(evaluations_path, std::ios::app);
  } else {
    std::error_code ignored;
    fs::remove(directory / "evaluations.csv", ignored);
  }
  return recorder;
}

void RunRecorder::check_written() const {
  if (!episodes_) {
    throw Error(fmt::format("writing '{}' failed", (directory_ / "episodes.csv").string()));
  }
}

void RunRecorder::record(const EpisodeRecord& episode) {
  const bool reports_furthest_state = episode.furthest_state.has_value();
  if (!furthest_state_column_) {
    furthest_state_column_ = reports_furthest_state;
    if (reports_furthest_state) {
      start_episodes(fmt::format("{},{}", kEpisodesHeader, kFurthestStateColumn));
    }
  }
  if (reports_furthest_state != *furthest_state_column_) {
    throw Error(fmt::format("episode {} {} furthest_state, unlike the first episode",
                            episode.episode,
                            reports_furthest_state ? "reports" : "does not report"));
  }
  // Returns print exactly (shortest round-trip); wall time to the microsecond.
  std::string row = fmt::format("{},{},{},{},{:.6f}", episode.episode, episode.episode_return,
                                episode.length, episode.total_steps, episode.wall_seconds);
  if (reports_furthest_state) row += fmt::format(",{}", *episode.furthest_state);
  episodes_ << row << '\n' << std::flush;
  check_written();
}

void RunRecorder::record(const EvaluationRecord& evaluation) {
  const fs::path path = directory_ / "evaluations.csv";
  if (!evaluations_.is_open()) {
    evaluations_.open(path, std::ios::trunc);
    evaluations_ << kEvaluationsHeader << '\n';
  }
  evaluations_ << fmt::format("{},{},{},{},{}\n", evaluation.total_steps, evaluation.episodes,
                              evaluation.mean_return, evaluation.min_return, evaluation.max_return)
               << std::flush;
  if (!evaluations_) throw Error(fmt::format("writing '{}' failed", path.string()));
}

void RunRecorder::write_summary(const nlohmann::json& summary) const {
  const fs::path final_path = directory_ / "summary.json";
  const fs::path temporary = directory_ / "summary.json.tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << summary.dump(2) << '\n';
    if (!out) throw Error(fmt::format("cannot write '{}'", temporary.string()));
  }
  fs::rename(temporary, final_path);
}

nlohmann::json run_summary(const std::string& who_key, const std::string& who,
                           const std::string& env, const EnvOptions& env_options,
                           std::uint64_t seed, const RunTotals& totals) {
  return {
      {who_key, who},
      {"env", env},
      {"env_options", env_options},
      {"seed", seed},
      {"episodes", totals.episodes},
      {"total_steps", totals.total_steps},
      {"wall_seconds", totals.wall_seconds},
      {"steps_per_second", totals.steps_per_second()},
  };
}

}  // namespace hdrl

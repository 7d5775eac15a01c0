// Running an experiment's pending trials as child processes, with a stand-in for the hdrl
// command: the arguments each gets, what it leaves in its directory, the progress reported and
// the failures named.

#include "hdrl/experiment/trial_runner.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "../support/scratch_directory.hpp"
#include "../support/trial_records.hpp"
#include "hdrl/error.hpp"
#include "hdrl/experiment/resume.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

Trial chain_trial(std::uint64_t seed) {
  return {.variant = "default",
          .algo = "qhd",
          .env = "Chain-10",
          .seed = seed,
          .episodes = 50,
          .steps = std::nullopt,
          .solve = std::nullopt};
}

const std::vector<Trial> kTrials{chain_trial(0), chain_trial(1)};

class TrialRunner : public testing::ScratchDirectoryTest {
 protected:
  // The time a finished run's summary.json records, over all its sittings.
  void record_wall_seconds(const Trial& trial, double seconds) const {
    fs::create_directories(dir_ / trial.directory());
    std::ofstream(dir_ / trial.directory() / "summary.json")
        << nlohmann::json{{"wall_seconds", seconds}}.dump();
  }

  // The forecast of the time left as the first trial of this sitting ends.
  std::optional<double> time_left_after_the_first(const std::vector<Trial>& finished_before) {
    std::optional<double> left;
    bool first = true;
    const TrialEvents events{
        .finished =
            [&](const Trial&, int, double, const RunStatus& status) {
              if (first) left = status.seconds_left;
              first = false;
            },
        .tick = {},
    };
    run_trials("/bin/true", kTrials, finished_before, 1, dir_, events);
    return left;
  }
};

TEST_F(TrialRunner, RunsTheCommandWithEachTrialsArgumentsAndDirectory) {
  run_trials("/bin/echo", kTrials, {}, 2, dir_, {});
  for (const Trial& trial : kTrials) {
    const fs::path directory = dir_ / trial.directory();
    EXPECT_EQ(read(directory / "log.txt"),
              fmt::format("{} --out {} --overwrite --checkpoint-every {}\n",
                          fmt::join(trial.train_arguments(), " "), directory.string(),
                          kTrialCheckpointEvery));
    EXPECT_TRUE(fs::exists(directory / "trial.json"));
  }
}

TEST_F(TrialRunner, ResumesATrialFromItsCheckpointAfterItsLogSoFar) {
  const Trial& trial = kTrials.front();
  write_trial_identity(dir_, trial);
  const fs::path directory = dir_ / trial.directory();
  testing::write_checkpoint(directory, testing::recorded_config_of(trial));
  std::ofstream(directory / "log.txt") << "the first sitting's output\n";
  run_trials("/bin/echo", {trial}, {}, 1, dir_, {});
  EXPECT_EQ(read(directory / "log.txt"),
            fmt::format("the first sitting's output\ntrain --resume {}\n", directory.string()));
}

TEST_F(TrialRunner, RecordsTheIdentityThatARerunChecks) {
  run_trials("/bin/true", kTrials, {}, 1, dir_, {});
  for (const Trial& trial : kTrials) {
    testing::write_summary(dir_ / trial.directory(), testing::recorded_config_of(trial));
  }
  EXPECT_TRUE(pending_trials(kTrials, dir_).empty());
}

TEST_F(TrialRunner, ReportsEachTrialAsItEndsCountingThoseFinishedBefore) {
  std::vector<std::size_t> done;
  const TrialEvents events{
      .finished =
          [&](const Trial& trial, int exit_code, double, const RunStatus& status) {
            EXPECT_EQ(exit_code, 0) << trial.seed;
            EXPECT_EQ(status.total, 5U);
            done.push_back(status.done);
          },
      .tick = {},
  };
  run_trials("/bin/true", kTrials, {chain_trial(2), chain_trial(3), chain_trial(4)}, 1, dir_,
             events);
  EXPECT_EQ(done, (std::vector<std::size_t>{4, 5}));
}

TEST_F(TrialRunner, ForecastsFromTheTimesThatTrialsFinishedBeforeRecorded) {
  // Two trials finished in an earlier sitting, in 100 s and 300 s. When the first of this
  // sitting's ends, at once, the second is expected to take the mean of the three, about 133 s:
  // without the earlier ones, next to nothing.
  const std::vector<Trial> before{chain_trial(2), chain_trial(3)};
  record_wall_seconds(before[0], 100.0);
  record_wall_seconds(before[1], 300.0);
  const std::optional<double> left = time_left_after_the_first(before);
  ASSERT_TRUE(left.has_value());
  EXPECT_NEAR(*left, 400.0 / 3.0, 1.0);
}

TEST_F(TrialRunner, ForecastsFromAResumedTrialsWholeRunNotItsLastSitting) {
  const Trial& resumed = kTrials.front();
  write_trial_identity(dir_, resumed);
  testing::write_checkpoint(dir_ / resumed.directory(), testing::recorded_config_of(resumed));
  record_wall_seconds(resumed, 500.0);
  const std::optional<double> left = time_left_after_the_first({});
  ASSERT_TRUE(left.has_value());
  EXPECT_DOUBLE_EQ(*left, 500.0) << "the second trial, expected to take as long as the first";
}

TEST_F(TrialRunner, NamesTheLogOfEveryFailedTrialOnceAllHaveEnded) {
  int ended = 0;
  const TrialEvents events{
      .finished = [&](const Trial&, int, double, const RunStatus&) { ++ended; }, .tick = {}};
  try {
    run_trials("/bin/false", kTrials, {}, 1, dir_, events);
    FAIL() << "failed trials went unreported";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("2 of 2 trials failed"));
    for (const Trial& trial : kTrials) {
      EXPECT_THAT(e.what(), HasSubstr((dir_ / trial.directory() / "log.txt").string()));
    }
  }
  EXPECT_EQ(ended, 2);
}

}  // namespace
}  // namespace hdrl

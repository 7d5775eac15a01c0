// Which trials a rerun of an experiment skips, starts over or refuses, from what their
// directories hold.

#include "hdrl/experiment/resume.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/trial_records.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/training_checkpoint.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Two configurations of two seeds each.
std::vector<Trial> two_by_two() {
  std::vector<Trial> trials;
  for (const char* algo : {"qhd", "bqhd"}) {
    for (std::uint64_t seed = 0; seed < 2; ++seed) {
      trials.push_back({.variant = "default",
                        .algo = algo,
                        .env = "Chain-10",
                        .seed = seed,
                        .episodes = 50,
                        .steps = std::nullopt,
                        .solve = std::nullopt});
    }
  }
  return trials;
}

using testing::recorded_config_of;

class TrialDirectories : public testing::ScratchDirectoryTest {
 protected:
  // What a trial's directory holds once `hdrl train` has finished it, with that config.
  void finish(const Trial& trial, const nlohmann::json& config) const {
    write_trial_identity(dir_, trial);
    testing::write_summary(dir_ / trial.directory(), config);
  }
  void finish(const Trial& trial) const { finish(trial, recorded_config_of(trial)); }

  // What it holds after an episode of a run with that config, stopped before it finished.
  void begin(const Trial& trial, const nlohmann::json& config) const {
    write_trial_identity(dir_, trial);
    testing::write_checkpoint(dir_ / trial.directory(), config);
  }
};

TEST_F(TrialDirectories, ContinuesATrialFromACheckpointOfItsOwnSettingsOnly) {
  const std::vector<Trial> trials = two_by_two();
  EXPECT_FALSE(has_resumable_checkpoint(dir_, trials[0]));
  write_trial_identity(dir_, trials[0]);
  EXPECT_FALSE(has_resumable_checkpoint(dir_, trials[0])) << "an identity without a checkpoint";
  begin(trials[0], recorded_config_of(trials[0]));
  EXPECT_TRUE(has_resumable_checkpoint(dir_, trials[0]));
  Trial longer = trials[0];
  longer.episodes = 80;  // the experiment changed since the checkpoint was written
  EXPECT_FALSE(has_resumable_checkpoint(dir_, longer));
  const fs::path directory = dir_ / trials[0].directory();
  testing::write_checkpoint(directory, recorded_config_of(trials[0]), /*finished=*/true);
  EXPECT_FALSE(has_resumable_checkpoint(dir_, trials[0])) << "a finished run starts over";
  const fs::path checkpoint = directory / kCheckpointFileName;
  std::ofstream(checkpoint, std::ios::trunc) << "damaged";
  EXPECT_FALSE(has_resumable_checkpoint(dir_, trials[0])) << "a damaged file starts over";
}

TEST_F(TrialDirectories, StartsOverACheckpointOfARunBegunWithAnotherDefault) {
  const Trial trial = two_by_two()[0];
  nlohmann::json older = recorded_config_of(trial);
  older["gamma"] = 0.95;  // as if the build that began it had another default discount
  begin(trial, older);
  EXPECT_FALSE(has_resumable_checkpoint(dir_, trial));
}

TEST_F(TrialDirectories, TakesAFinishedTrialWhoseSettingsNowPinAKeyAtTheValueItHad) {
  const Trial trial = two_by_two()[0];
  finish(trial);
  Trial pinned = trial;
  pinned.sets = {"gamma=0.99"};  // the preset's own discount, now stated by the experiment
  ASSERT_EQ(recorded_config_of(pinned), recorded_config_of(trial));
  EXPECT_TRUE(pending_trials({pinned}, dir_).empty());
  begin(trial, recorded_config_of(trial));
  fs::remove(dir_ / trial.directory() / "summary.json");
  EXPECT_TRUE(has_resumable_checkpoint(dir_, pinned));
}

TEST_F(TrialDirectories, RefusesAFinishedTrialThatRanWithAnotherDefaultNamingTheKey) {
  const Trial trial = two_by_two()[1];
  nlohmann::json older = recorded_config_of(trial);
  older["gamma"] = 0.95;
  finish(trial, older);
  const std::string message = testing::error_of([&] { pending_trials({trial}, dir_); });
  EXPECT_THAT(message, HasSubstr((dir_ / trial.directory()).string()));
  EXPECT_THAT(message, HasSubstr("gamma = 0.95 where this experiment's trial has 0.99"));
}

TEST_F(TrialDirectories, RefusesAFinishedTrialWhoseSummaryRecordsNoConfig) {
  const Trial trial = two_by_two()[0];
  write_trial_identity(dir_, trial);
  std::ofstream(dir_ / trial.directory() / "summary.json") << "{}";
  EXPECT_THAT(testing::error_of([&] { pending_trials({trial}, dir_); }),
              HasSubstr("its summary.json records no config"));
}

TEST_F(TrialDirectories, HasEveryTrialPendingBeforeAnyRan) {
  EXPECT_EQ(pending_trials(two_by_two(), dir_).size(), 4U);
}

TEST_F(TrialDirectories, TellsTheFinishedTrialsFromThePendingOnesKeepingTheirOrder) {
  const std::vector<Trial> trials = two_by_two();
  finish(trials[0]);
  finish(trials[2]);
  const std::vector<Trial> pending = pending_trials(trials, dir_);
  ASSERT_EQ(pending.size(), 2U);
  EXPECT_EQ(pending[0].directory(), trials[1].directory());
  EXPECT_EQ(pending[1].directory(), trials[3].directory());
  const std::vector<Trial> finished = finished_trials(trials, pending);
  ASSERT_EQ(finished.size(), 2U);
  EXPECT_EQ(finished[0].directory(), trials[0].directory());
  EXPECT_EQ(finished[1].directory(), trials[2].directory());
}

TEST_F(TrialDirectories, StartsOverATrialThatBeganButDidNotFinish) {
  const std::vector<Trial> trials = two_by_two();
  write_trial_identity(dir_, trials[0]);
  EXPECT_TRUE(fs::exists(dir_ / trials[0].directory() / "trial.json"));
  EXPECT_EQ(pending_trials(trials, dir_).size(), 4U);
}

TEST_F(TrialDirectories, RefusesAFinishedTrialRunWithOtherSettings) {
  std::vector<Trial> trials = two_by_two();
  finish(trials[1]);
  trials[1].episodes = 400;  // the same directory, other arguments
  try {
    pending_trials(trials, dir_);
    FAIL() << "a trial of other settings was taken as finished";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir_ / trials[1].directory()).string()));
    EXPECT_THAT(e.what(), HasSubstr("holds a finished trial run with other settings"));
  }
}

TEST_F(TrialDirectories, RefusesAFinishedTrialWhoseSettingsAreMissingOrUnreadable) {
  const std::vector<Trial> trials = two_by_two();
  finish(trials[0]);
  finish(trials[1]);
  fs::remove(dir_ / trials[0].directory() / "trial.json");
  std::ofstream(dir_ / trials[1].directory() / "trial.json") << "{\"arguments\": [";
  for (const Trial& damaged : {trials[0], trials[1]}) {
    try {
      pending_trials({damaged}, dir_);
      FAIL() << "a finished trial of unknown settings was taken as finished";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr((dir_ / damaged.directory()).string()));
      EXPECT_THAT(e.what(), HasSubstr("trial.json is missing or unreadable"));
    }
  }
}

TEST(FinishedConfigurations, LeaveOutWholeAConfigurationWithASeedPending) {
  const std::vector<Trial> trials = two_by_two();
  const FinishedConfigurations finished = finished_configurations(trials, {trials[3]});
  EXPECT_EQ(finished.finished, 1U);
  EXPECT_EQ(finished.total, 2U);
  ASSERT_EQ(finished.trials.size(), 2U);
  for (const Trial& trial : finished.trials) EXPECT_EQ(trial.algo, "qhd");
}

TEST(FinishedConfigurations, AreNoneWhileEveryConfigurationHasAPendingSeed) {
  const std::vector<Trial> trials = two_by_two();
  const FinishedConfigurations finished = finished_configurations(trials, {trials[0], trials[2]});
  EXPECT_EQ(finished.finished, 0U);
  EXPECT_TRUE(finished.trials.empty());
}

}  // namespace
}  // namespace hdrl

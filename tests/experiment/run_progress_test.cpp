// The time-left forecast of a run of trials: each trial's expected time from those that
// finished, and the work left shared among the jobs.

#include "hdrl/experiment/run_progress.hpp"

#include <gtest/gtest.h>

#include <initializer_list>

namespace hdrl {
namespace {

using Clock = RunProgress::Clock;
using std::chrono::seconds;

Trial trial_of(const std::string& algo, const std::string& env, std::uint64_t seed = 0) {
  return {.variant = "default",
          .algo = algo,
          .env = env,
          .seed = seed,
          .episodes = std::nullopt,
          .steps = std::nullopt,
          .solve = std::nullopt};
}

struct FinishedTrial {
  const char* algo;
  const char* env;
  double seconds;
};

Forecast forecast_after(std::initializer_list<FinishedTrial> finished) {
  Forecast forecast;
  for (const auto& [algo, env, time] : finished) forecast.add(trial_of(algo, env), time);
  return forecast;
}

TEST(Forecast, KnowsNothingBeforeATrialFinished) {
  EXPECT_FALSE(Forecast().expected(trial_of("qhd", "Chain-10")).has_value());
}

TEST(Forecast, TakesTheMeanOfTheSameAlgorithmAndEnvironmentFirst) {
  const Forecast forecast = forecast_after({{"qhd", "Chain-10", 10.0},
                                            {"qhd", "Chain-10", 20.0},
                                            {"qhd", "CartPole-v1", 90.0},
                                            {"bqhd", "Chain-10", 1000.0}});
  EXPECT_DOUBLE_EQ(*forecast.expected(trial_of("qhd", "Chain-10", 4)), 15.0);
  // Chain-30: no trial of it finished, nor of a second Chain size; the other qhd trials stand
  // in.
  EXPECT_DOUBLE_EQ(*forecast.expected(trial_of("qhd", "Chain-30")), 40.0);
  // tqhd: none finished; every trial stands in.
  EXPECT_DOUBLE_EQ(*forecast.expected(trial_of("tqhd", "Chain-10")), 280.0);
}

TEST(Forecast, ExtrapolatesAFamilysFinishedSizesByAPowerLawInN) {
  // Seconds growing as N^2: 100 at N = 10, 400 at N = 20; another family's and another
  // algorithm's trials play no part.
  const Forecast forecast = forecast_after({{"bdqn", "DeepSea-10", 90.0},
                                            {"bdqn", "DeepSea-10", 110.0},
                                            {"bdqn", "DeepSea-20", 400.0},
                                            {"bdqn", "Chain-40", 1.0},
                                            {"qhd", "DeepSea-30", 1.0}});
  EXPECT_NEAR(*forecast.expected(trial_of("bdqn", "DeepSea-40")), 1600.0, 1e-6);
  EXPECT_NEAR(*forecast.expected(trial_of("bdqn", "DeepSea-15")), 225.0, 1e-6);
}

TEST(Forecast, NeedsTwoSizesOfAFamilyToExtrapolate) {
  const Forecast forecast =
      forecast_after({{"bdqn", "DeepSea-10", 100.0}, {"bdqn", "Chain-10", 300.0}});
  // One size gives no slope: the mean of bdqn's trials stands in.
  EXPECT_DOUBLE_EQ(*forecast.expected(trial_of("bdqn", "DeepSea-40")), 200.0);
}

class FourTrialsTwoAtATime : public ::testing::Test {
 protected:
  const Clock::time_point start_{};
  RunProgress progress_{{trial_of("qhd", "Chain-10", 0), trial_of("qhd", "Chain-10", 1),
                         trial_of("qhd", "Chain-10", 2), trial_of("qhd", "Chain-10", 3)},
                        /*finished_before=*/3,
                        /*jobs=*/2,
                        start_};
};

TEST_F(FourTrialsTwoAtATime, CountsTheTrialsFinishedBeforeAmongTheDone) {
  progress_.started(0, start_);
  progress_.started(1, start_);
  const RunStatus status = progress_.status(start_ + seconds(5));
  EXPECT_EQ(status.done, 3U);
  EXPECT_EQ(status.total, 7U);
  EXPECT_EQ(status.running, 2U);
  EXPECT_EQ(status.left, 2U);
  EXPECT_DOUBLE_EQ(status.elapsed_seconds, 5.0);
  EXPECT_FALSE(status.seconds_left.has_value()) << "no trial of this run has finished yet";
}

TEST_F(FourTrialsTwoAtATime, SharesTheExpectedTimeOfTheRestAmongTheJobs) {
  progress_.started(0, start_);
  progress_.started(1, start_);
  progress_.finished(0, 0, 10.0);
  progress_.started(2, start_ + seconds(10));
  const RunStatus status = progress_.status(start_ + seconds(14));
  EXPECT_EQ(status.done, 4U);
  EXPECT_EQ(status.running, 2U);
  EXPECT_EQ(status.left, 1U);
  // Trial 1 has run 14 s of an expected 10: nothing left of it, not less. Trial 2 has 6 s
  // left, trial 3 all its 10: 16 s of work on two jobs.
  ASSERT_TRUE(status.seconds_left.has_value());
  EXPECT_DOUBLE_EQ(*status.seconds_left, 8.0);
}

TEST_F(FourTrialsTwoAtATime, ForecastsFromTheFinishedTrialsOnlyNotTheFailedOnes) {
  progress_.started(0, start_);
  progress_.started(1, start_);
  progress_.finished(0, 1, 2.0);
  EXPECT_FALSE(progress_.status(start_ + seconds(2)).seconds_left.has_value());
  progress_.finished(1, 0, 30.0);
  progress_.started(2, start_ + seconds(30));
  progress_.started(3, start_ + seconds(30));
  // Two trials of an expected 30 s each, both 10 s in: 40 s of work on two jobs.
  EXPECT_DOUBLE_EQ(*progress_.status(start_ + seconds(40)).seconds_left, 20.0);
}

TEST_F(FourTrialsTwoAtATime, ForecastsFromTrialsWhoseWholeRunsTimeIsKnownOnly) {
  progress_.started(0, start_);
  progress_.started(1, start_);
  progress_.finished(0, 0, std::nullopt);
  EXPECT_FALSE(progress_.status(start_ + seconds(1)).seconds_left.has_value());
  progress_.finished(1, 0, 30.0);
  progress_.started(2, start_ + seconds(30));
  progress_.started(3, start_ + seconds(30));
  EXPECT_DOUBLE_EQ(*progress_.status(start_ + seconds(40)).seconds_left, 20.0);
}

TEST_F(FourTrialsTwoAtATime, HasNoTimeLeftOnceEveryTrialEnded) {
  for (std::size_t i = 0; i < 4; ++i) {
    progress_.started(i, start_);
    progress_.finished(i, 0, 1.0);
  }
  const RunStatus status = progress_.status(start_ + seconds(4));
  EXPECT_EQ(status.done, 7U);
  EXPECT_EQ(status.left, 0U);
  EXPECT_DOUBLE_EQ(*status.seconds_left, 0.0);
}

}  // namespace
}  // namespace hdrl

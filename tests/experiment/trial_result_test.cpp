// A finished trial read back from its files, with and without the furthest_state column, and
// the aggregate's furthest_state metric, which only environments that report one get.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "hdrl/experiment/aggregate.hpp"
#include "synthetic_results.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

class TrialResultFiles : public testing::ScratchDirectoryTest {
 protected:
  void write_trial(const std::string& episodes_csv) const {
    const std::filesystem::path directory = dir_ / trial_.directory();
    std::filesystem::create_directories(directory);
    std::ofstream(directory / "summary.json")
        << R"({"wall_seconds": 0.5, "total_steps": 12, "episodes": 3})";
    std::ofstream(directory / "episodes.csv") << episodes_csv;
  }
  TrialResult read() const { return read_trial_result(dir_, trial_); }

  Trial trial_{.variant = "default",
               .algo = "bqhd",
               .env = "Chain-10",
               .seed = 1,
               .sets = {},
               .episodes = 3,
               .steps = std::nullopt,
               .solve = std::nullopt};
};

TEST_F(TrialResultFiles, ReadsTheReturnsAndTimesOfAFileWithoutFurthestState) {
  write_trial(
      "episode,return,length,total_steps,wall_seconds\n"
      "1,0.5,4,4,0.125000\n2,-1,4,8,0.250000\n3,10,4,12,0.500000\n");
  const TrialResult result = read();
  EXPECT_EQ(result.returns, (std::vector<double>{0.5, -1, 10}));
  EXPECT_EQ(result.wall_seconds, (std::vector<double>{0.125, 0.25, 0.5}));
  EXPECT_TRUE(result.furthest_states.empty());
}

TEST_F(TrialResultFiles, ReadsTheFurthestStateColumnBesideTheOthers) {
  write_trial(
      "episode,return,length,total_steps,wall_seconds,furthest_state\n"
      "1,0.5,4,4,0.125000,3\n2,-1,4,8,0.250000,7\n3,10,4,12,0.500000,5\n");
  const TrialResult result = read();
  EXPECT_EQ(result.returns, (std::vector<double>{0.5, -1, 10}));
  EXPECT_EQ(result.wall_seconds, (std::vector<double>{0.125, 0.25, 0.5}));
  EXPECT_EQ(result.furthest_states, (std::vector<double>{3, 7, 5}));
}

TEST_F(TrialResultFiles, NamesARowWithTooFewFields) {
  write_trial("episode,return,length,total_steps,wall_seconds,furthest_state\n1,0.5,4,4,0.1\n");
  EXPECT_THAT(testing::error_of([&] { read(); }),
              HasSubstr("episodes.csv:2: expected 6 fields, got 5"));
}

TEST_F(TrialResultFiles, NamesAHeaderWithoutTheReturns) {
  write_trial("episode,length,total_steps,wall_seconds\n1,4,4,0.1\n");
  EXPECT_THAT(testing::error_of([&] { read(); }),
              HasSubstr("episodes.csv:1: the header 'episode,length,total_steps,wall_seconds' "
                        "has no column 'return'"));
}

TEST(FurthestStateMetric, IsTheFurthestStateOfAnyEpisodePerSeed) {
  const ExperimentSpec spec = testing::small_chain_experiment();
  std::vector<TrialResult> results = testing::synthetic_results(spec);
  for (TrialResult& result : results) {
    const double seed = static_cast<double>(result.trial.seed);
    result.furthest_states = {2, 4 + seed, 3};
  }
  const Aggregate aggregate = hdrl::aggregate(spec, results, true);
  ASSERT_EQ(aggregate.groups.size(), 2U);
  for (const GroupSummary& group : aggregate.groups) {
    ASSERT_TRUE(group.metrics.contains("furthest_state")) << group.algo;
    EXPECT_EQ(group.metrics.at("furthest_state").values, (std::vector<double>{4, 5})) << group.algo;
  }
}

TEST(FurthestStateMetric, IsLeftOutForAnEnvironmentThatReportsNone) {
  const ExperimentSpec spec = testing::small_chain_experiment();
  const Aggregate aggregate = hdrl::aggregate(spec, testing::synthetic_results(spec), true);
  for (const GroupSummary& group : aggregate.groups) {
    EXPECT_FALSE(group.metrics.contains("furthest_state")) << group.algo;
  }
}

}  // namespace
}  // namespace hdrl

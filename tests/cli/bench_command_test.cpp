#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;
using testing::run_hdrl;

class BenchCommand : public testing::ScratchDirectoryTest {
 protected:
  // Run from the scratch directory, so that anything the bench wrote would be found there.
  testing::CommandResult bench(const std::string& arguments) const {
    return testing::run_command("cd '" + dir_.string() + "' && '" + HDRL_COMMAND + "' bench " +
                                arguments);
  }
  // What the bench printed on stdout alone.
  testing::CommandResult bench_stdout(const std::string& arguments) const {
    return testing::run_command("(cd '" + dir_.string() + "' && '" + HDRL_COMMAND + "' bench " +
                                arguments + " 2> /dev/null)");
  }
};

TEST_F(BenchCommand, TimesEachAlgorithmInTheOrderGivenAndReportsEveryRepetitionAsJson) {
  // BQHD's Chain warm-up of 20 episodes outlasts 50 steps: its note goes to stderr.
  const auto result = bench_stdout(
      "--algos qhd,bqhd --env Chain-10 --steps 200 --warmup 50 --reps 3 --set dim=256 --json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto report = nlohmann::json::parse(result.output);
  EXPECT_EQ(report["env"], "Chain-10");
  EXPECT_EQ(report["timed_steps"], 200);
  EXPECT_EQ(report["warmup_steps"], 50);
  EXPECT_EQ(report["repetitions"], 3);
  const std::string version = run_hdrl("--version").output;
  EXPECT_THAT(version, HasSubstr("(kernels: " + report["kernels"].get<std::string>() + ")"));
  ASSERT_EQ(report["results"].size(), 2U);
  for (const auto& [index, algo] :
       std::vector<std::pair<int, std::string>>{{0, "qhd"}, {1, "bqhd"}}) {
    SCOPED_TRACE(algo);
    const auto& row = report["results"][index];
    EXPECT_EQ(row["algo"], algo);
    const auto samples = row["steps_per_second"].get<std::vector<double>>();
    ASSERT_EQ(samples.size(), 3U);
    std::vector<double> sorted = samples;
    std::ranges::sort(sorted);
    EXPECT_GT(sorted.front(), 0.0);
    EXPECT_DOUBLE_EQ(row["median_steps_per_second"].get<double>(), sorted[1]);
    EXPECT_DOUBLE_EQ(row["median_us_per_step"].get<double>(), 1e6 / sorted[1]);
  }
  EXPECT_TRUE(fs::is_empty(dir_)) << "a bench writes nothing";
}

TEST_F(BenchCommand, PrintsATableWithEachMedianOverTheFirstAlgorithms) {
  const auto result =
      bench("--algos bqhd,tqhd --env CartPole-v1 --steps 100 --warmup 40 --reps 1 --set dim=256");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("CartPole-v1, 100 steps timed after a 40-step warm-up, seed 0, medians of "
                        "1 repetitions, kernels: "));
  EXPECT_THAT(result.output, MatchesRegex("(.|\n)*\nalgo +steps/s +us/step +slowest \\.\\. "
                                          "fastest +/ bqhd\n(.|\n)*"));
  EXPECT_THAT(result.output, MatchesRegex("(.|\n)*\nbqhd +[0-9]+ +[0-9.]+ +[0-9]+ \\.\\. [0-9]+ "
                                          "+1\\.00x\ntqhd +[0-9]+ +[0-9.]+ +[0-9]+ \\.\\. [0-9]+ "
                                          "+[0-9.]+x\n"));
}

TEST_F(BenchCommand, SaysWhenTheUpdatesStartAfterTheWarmUp) {
  const auto steps = bench("--algos qhd --steps 10 --warmup 5 --reps 1 --set dim=64");
  ASSERT_EQ(steps.exit_code, 0) << steps.output;
  EXPECT_THAT(steps.output, HasSubstr("note: qhd's updates start at step 32, after the 5-step "
                                      "warm-up: some timed steps make none"));
  const auto episodes = bench(
      "--algos bqhd --env Chain-10 --steps 10 --warmup 5 --reps 1 --set "
      "dim=64 --set learning_starts=3 --set learning_starts_unit=episodes");
  ASSERT_EQ(episodes.exit_code, 0) << episodes.output;
  EXPECT_THAT(episodes.output, HasSubstr("note: bqhd's updates start after 3 episodes, which the "
                                         "5-step warm-up may not reach"));
  const auto json = bench("--algos qhd --steps 10 --warmup 5 --reps 1 --set dim=64 --json");
  EXPECT_THAT(json.output, HasSubstr("note: qhd's updates start at step 32")) << "also with --json";
  // Step 32 is the first timed step after a warm-up of 31, and it makes the first update.
  const auto enough = bench("--algos qhd --steps 10 --warmup 31 --reps 1 --set dim=64");
  EXPECT_THAT(enough.output, Not(HasSubstr("note:")));
}

TEST_F(BenchCommand, NamesBadInputInOneLineAndTimesNothing) {
  for (const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
           {"--steps 0", "--steps must be positive, got 0"},
           {"--reps -2", "--reps must be positive, got -2"},
           {"--warmup -1", "--warmup must not be negative, got -1"},
           {"--algos qhd,bqhd,qhd", "--algos names qhd twice"},
           {"--algos qhd,nope", "unknown algorithm 'nope'"},
           {"--env Nope", "unknown environment 'Nope'"},
           {"--set dim=0", "config key 'dim' = 0 is outside"},
           {"--env-opt max_steps", "max_steps"},
       }) {
    SCOPED_TRACE(arguments);
    const auto result = bench(arguments);
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_THAT(result.output, MatchesRegex("hdrl: error: [^\n]*" + message + "[^\n]*\n"));
  }
}

}  // namespace
}  // namespace hdrl

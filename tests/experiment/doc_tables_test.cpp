// The scripts that turn an experiment's outputs into docs/REPRODUCTION.md's tables, run on
// --quick experiments: one row per group, the numbers of the aggregate, usage errors named.

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/command.hpp"
#include "../support/lines.hpp"
#include "../support/scratch_directory.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::lines_of;
using testing::run_command;
using testing::run_hdrl;
using ::testing::StartsWith;

// A Markdown table row's cells, without the outer bars.
std::vector<std::string> cells_of(const std::string& row) {
  std::vector<std::string> cells;
  std::istringstream in(row.substr(1));
  for (std::string cell; std::getline(in, cell, '|');) {
    cells.push_back(cell.substr(1, cell.size() - 2));
  }
  return cells;
}

class DocTables : public testing::ScratchDirectoryTest {
 protected:
  void run_experiment(const std::string& arguments) {
    const auto result = run_hdrl(fmt::format("experiment {} --quick --no-plot --out '{}'",
                                             arguments, (dir_ / "experiment").string()));
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }

  nlohmann::json aggregate() const {
    return nlohmann::json::parse(read(dir_ / "experiment" / "aggregate.json"));
  }

  testing::CommandResult script(const std::string& name, const std::string& arguments) const {
    return run_command(fmt::format("'{}' '{}/scripts/{}' '{}' {}", HDRL_PYTHON, HDRL_SOURCE_DIR,
                                   name, (dir_ / "experiment").string(), arguments));
  }

  // A file of trial DIR/trials/GROUP/seed-SEED, GROUP being VARIANT/ALGO/ENV.
  void write_trial_file(const std::string& group, int seed, const std::string& name,
                        const std::string& contents) {
    const fs::path trial = dir_ / "experiment" / "trials" / group / fmt::format("seed-{}", seed);
    fs::create_directories(trial);
    write_file((trial / name).lexically_relative(dir_).string(), contents);
  }

  // The script's table, line by line; none if it failed.
  std::vector<std::string> table(const std::string& name, const std::string& arguments) const {
    const auto result = script(name, arguments);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return result.exit_code == 0 ? lines_of(result.output) : std::vector<std::string>{};
  }
};

TEST_F(DocTables, ExperimentTableHasARowPerGroupWithTheFinalReturnOfEverySeed) {
  run_experiment("fig8a");
  const auto lines = table("experiment_table.py", "");
  const nlohmann::json groups = aggregate()["groups"];
  ASSERT_EQ(lines.size(), 2 + groups.size());
  EXPECT_THAT(lines[0], StartsWith("| variant | algo | env | seeds | final return"));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto cells = cells_of(lines[2 + g]);
    ASSERT_EQ(cells.size(), cells_of(lines[0]).size()) << lines[2 + g];
    EXPECT_EQ(cells[0], groups[g]["variant"]);
    EXPECT_EQ(cells[1], groups[g]["algo"]);
    std::vector<std::string> per_seed;
    for (const auto& value : groups[g]["metrics"]["final_return"]["values"]) {
      per_seed.push_back(fmt::format("{:.0f}", value.get<double>()));
    }
    EXPECT_EQ(cells[6], fmt::format("{}", fmt::join(per_seed, ", ")));
  }
}

TEST_F(DocTables, ExperimentTableByLengthHasAColumnPerChainLengthAndARowPerAlgorithm) {
  run_experiment("chain --algos qhd,bqhd");
  const auto lines = table("experiment_table.py", "--by-length");
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0], "| algo | N = 10 | N = 20 |");
  for (const auto& [row, algo] : {std::pair{2, "qhd"}, std::pair{3, "bqhd"}}) {
    const auto cells = cells_of(lines[static_cast<std::size_t>(row)]);
    ASSERT_EQ(cells.size(), 3U) << lines[static_cast<std::size_t>(row)];
    EXPECT_EQ(cells[0], algo);
    for (std::size_t n = 1; n < cells.size(); ++n) EXPECT_THAT(cells[n], HasSubstr(" of 2"));
  }
}

TEST_F(DocTables, ExperimentTableByLengthGivesEachVariantOfATuningExperimentItsOwnRow) {
  run_experiment("tuning-deepsea");
  const auto lines = table("experiment_table.py", "--by-length");
  const nlohmann::json groups = aggregate()["groups"];
  ASSERT_GT(groups.size(), 1U);
  ASSERT_EQ(lines.size(), 2 + groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    EXPECT_EQ(cells_of(lines[2 + g])[0],
              fmt::format("{} {}", groups[g]["variant"].get<std::string>(),
                          groups[g]["algo"].get<std::string>()));
  }
}

TEST_F(DocTables, EpisodeCountsCountEveryEpisodeOfEveryTrial) {
  run_experiment("chain --algos qhd --envs Chain-10");
  const auto lines = table("episode_counts.py", "--min-return 0");
  ASSERT_EQ(lines.size(), 3U);
  const auto cells = cells_of(lines[2]);
  ASSERT_EQ(cells.size(), 8U);
  EXPECT_EQ(cells[2], "Chain-10");
  // Every return is >= 0 on the chain: 2 seeds x 3 episodes, each one of N + 8 = 18 steps.
  EXPECT_EQ(cells[3], "6 of 6");
  EXPECT_EQ(cells[5], "18");
}

TEST_F(DocTables, EpisodeCountsAfterAnEpisodeCountOnlyTheLaterOnesAndCanGiveEachSeedARow) {
  // Seed s returns 100 from episode 3 + s on, in 40 + 10 s steps; the misses take 250.
  for (const int seed : {0, 1}) {
    std::string csv = "episode,return,length,total_steps,wall_seconds\n";
    for (int episode = 1; episode <= 6; ++episode) {
      const bool reached = episode >= 3 + seed;
      csv += fmt::format("{},{},{},0,0.1\n", episode, reached ? 100 : 0,
                         reached ? 40 + 10 * seed : 250);
    }
    write_trial_file("default/bqhd/Acrobot-sparse", seed, "episodes.csv", csv);
  }
  const auto lines = table("episode_counts.py", "--min-return 100 --after 2 --per-seed");
  ASSERT_EQ(lines.size(), 4U);
  const auto first_seed = cells_of(lines[2]);
  const auto second_seed = cells_of(lines[3]);
  ASSERT_EQ(first_seed.size(), 8U);
  ASSERT_EQ(second_seed.size(), 8U);
  EXPECT_EQ(first_seed[2], "Acrobot-sparse seed-0");
  EXPECT_EQ(first_seed[3], "4 of 4");
  EXPECT_EQ(first_seed[7], "40");
  EXPECT_EQ(second_seed[3], "3 of 4");
  EXPECT_EQ(second_seed[5], "100");  // (250 + 3 x 50) / 4
  EXPECT_EQ(second_seed[7], "50");
  const auto pooled = table("episode_counts.py", "--min-return 100 --after 2");
  ASSERT_EQ(pooled.size(), 3U);
  EXPECT_EQ(cells_of(pooled[2])[3], "7 of 8");
}

TEST_F(DocTables, FirstReachFindsTheFirstWholeWindowAtTheThresholdAndCountsTheBudget) {
  // Seed 0: returns 0 for ten episodes, then 10: the 20-episode average first reaches 5 at
  // episode 20 (ten 0s and ten 10s), after 20 x 7 = 140 steps. Seed 1 never returns more than 0.
  for (const int seed : {0, 1}) {
    std::string csv = "episode,return,length,total_steps,wall_seconds,furthest_state\n";
    for (int episode = 1; episode <= 30; ++episode) {
      const int episode_return = seed == 0 && episode > 10 ? 10 : 0;
      csv += fmt::format("{},{},7,{},0.1,1\n", episode, episode_return, 7 * episode);
    }
    write_trial_file("zoo/ddqn/Chain-10", seed, "episodes.csv", csv);
  }
  const auto lines = table("first_reach.py", "--threshold Chain-10=5 --within Chain-10=100");
  ASSERT_EQ(lines.size(), 3U);
  const auto cells = cells_of(lines[2]);
  ASSERT_EQ(cells.size(), 8U);
  EXPECT_EQ(cells[4], "20 (140), never");
  EXPECT_EQ(cells[5], "0 of 2 within 100 steps");  // 140 steps is past the budget
  const auto generous = table("first_reach.py", fmt::format("--threshold Chain-10=5 --plot '{}'",
                                                            (dir_ / "reach.png").string()));
  ASSERT_EQ(generous.size(), 3U);
  // Without a budget, the seed that never reached it shows its best 20-episode average.
  EXPECT_EQ(cells_of(generous[2])[4], "20 (140), never (best 0)");
  EXPECT_EQ(cells_of(generous[2])[5], "1 of 2");
  EXPECT_EQ(cells_of(generous[2])[6], "20");   // median episode
  EXPECT_EQ(cells_of(generous[2])[7], "140");  // median steps
  EXPECT_GT(fs::file_size(dir_ / "reach.png"), 1000U);
}

TEST_F(DocTables, FirstReachReadsGreedyEvaluationsWhenAsked) {
  write_trial_file("zoo/ddqn/CartPole-v1", 3, "evaluations.csv",
                   "total_steps,episodes,mean_return,min_return,max_return\n"
                   "2500,90,120,9,500\n5000,130,480,400,500\n7500,150,500,500,500\n");
  const auto lines = table("first_reach.py", "--evaluations --threshold CartPole-v1=475");
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_THAT(lines[0], HasSubstr("greedy evaluation's mean"));
  EXPECT_EQ(cells_of(lines[2])[4], "130 (5000)");
}

TEST_F(DocTables, FurthestStatesGiveEachTrialItsDeepestStateWhenFirstReachedAndTheShallowLateOnes) {
  // Episodes reach states 1, 4, 2, 4, 1, 2 of a DeepSea-5 (columns 0-4).
  std::string csv = "episode,return,length,total_steps,wall_seconds,furthest_state\n";
  const std::vector<int> states{1, 4, 2, 4, 1, 2};
  for (std::size_t e = 0; e < states.size(); ++e) {
    csv += fmt::format("{},0,5,{},0.1,{}\n", e + 1, 5 * (e + 1), states[e]);
  }
  write_trial_file("default/bdqn/DeepSea-5", 7, "episodes.csv", csv);
  const auto lines = table("furthest_states.py", "--last 4 --shallow 1");
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_THAT(lines[0], HasSubstr("of the last 4, at most state 1"));
  const auto cells = cells_of(lines[2]);
  ASSERT_EQ(cells.size(), 9U);
  EXPECT_EQ(cells[3], "7");
  EXPECT_EQ(cells[4], "6");       // episodes
  EXPECT_EQ(cells[5], "4");       // the deepest state
  EXPECT_EQ(cells[6], "2");       // first reached at episode 2
  EXPECT_EQ(cells[7], "2");       // by two episodes
  EXPECT_EQ(cells[8], "1 of 4");  // of 2, 4, 1, 2 only the 1
}

TEST_F(DocTables, ScriptsNameWhatIsMissingAndFail) {
  fs::create_directories(dir_ / "experiment");
  const auto usage = script("experiment_table.py", "--by-size");
  EXPECT_NE(usage.exit_code, 0);
  EXPECT_THAT(usage.output, HasSubstr("usage: experiment_table.py DIR [--by-length]"));
  const auto counts = script("episode_counts.py", "");
  EXPECT_NE(counts.exit_code, 0);
  EXPECT_THAT(counts.output, HasSubstr("no finished trials under trials/"));
  const auto reach = script("first_reach.py", "--threshold CartPole-v1");
  EXPECT_NE(reach.exit_code, 0);
  EXPECT_THAT(reach.output, HasSubstr("--threshold 'CartPole-v1' is not ENV=VALUE"));
  write_trial_file("default/bqhd/CartPole-v1", 0, "episodes.csv",
                   "episode,return,length,total_steps,wall_seconds\n1,9,9,9,0.1\n");
  const auto depth = script("furthest_states.py", "");
  EXPECT_NE(depth.exit_code, 0);
  EXPECT_THAT(depth.output, HasSubstr("no furthest_state column"));
}

}  // namespace
}  // namespace hdrl

// `hdrl train --algo ddqn|tdqn|bdqn` end to end: the run's files, its config and its repeatability.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/test_names.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using testing::run_hdrl;

// Suite names carry ddqn/bdqn/tdqn in lower case so that `ctest -R dqn` selects them.
class DdqnTrainCommand : public testing::ScratchDirectoryTest {};

TEST_F(DdqnTrainCommand, TrainsDdqnWithItsPresetAndRawObservations) {
  const auto result =
      run_hdrl("train --algo ddqn --env CartPole-v1 --episodes 5 --seed 1 --out " + out("run"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string csv = read(dir_ / "run" / "episodes.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  const auto summary = nlohmann::json::parse(read(dir_ / "run" / "summary.json"));
  EXPECT_EQ(summary["algo"], "ddqn");
  EXPECT_EQ(summary["config"]["hidden_sizes"], nlohmann::json::parse("[128, 256]"));
  EXPECT_EQ(summary["config"]["learning_rate"], 1e-3);
  EXPECT_EQ(summary["config"]["batch_size"], 64);
  EXPECT_EQ(summary["config"]["ensemble_size"], 1);
  EXPECT_EQ(summary["config"]["threads"], 1);
  // CartPole's encoder bandwidth is an HDC setting: the DQNs get the observations as they are.
  EXPECT_EQ(summary["config"]["obs_scale"], nlohmann::json::array());
}

class DqnTrainCommandRepeat : public DdqnTrainCommand,
                              public ::testing::WithParamInterface<std::string> {};

TEST_P(DqnTrainCommandRepeat, IsBitForBitRepeatableForTheSameSeed) {
  const std::string args =
      "train --algo " + GetParam() +
      " --env CartPole-v1 --steps 400 --seed 7 --set hidden_sizes=32,32 --out ";
  ASSERT_EQ(run_hdrl(args + out("a")).exit_code, 0);
  ASSERT_EQ(run_hdrl(args + out("b")).exit_code, 0);
  EXPECT_EQ(without_wall_time(read(dir_ / "a" / "episodes.csv")),
            without_wall_time(read(dir_ / "b" / "episodes.csv")));
}

INSTANTIATE_TEST_SUITE_P(DqnAlgorithms, DqnTrainCommandRepeat,
                         ::testing::Values("ddqn", "tdqn", "bdqn"), testing::CamelCaseName());

TEST_F(DdqnTrainCommand, RejectsAHiddenLayerOfWidthZero) {
  const auto result =
      run_hdrl("train --algo ddqn --env CartPole-v1 --episodes 1 --set hidden_sizes=64,0 --out " +
               out("run"));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("'hidden_sizes'"));
}

TEST_F(DdqnTrainCommand, ListsEveryAlgorithmInItsHelp) {
  EXPECT_THAT(run_hdrl("train --help").output, HasSubstr("qhd, tqhd, bqhd, ddqn, tdqn, bdqn"));
}

}  // namespace
}  // namespace hdrl

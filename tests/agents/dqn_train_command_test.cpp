// `hdrl train --algo ddqn|tdqn|bdqn` end to end: the run's files, its config and its repeatability.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/command.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run_hdrl;

// Suite names carry ddqn/bdqn/tdqn in lower case so that `ctest -R dqn` selects them.
class DdqnTrainCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = test->name();
    std::replace(name.begin(), name.end(), '/', '-');  // a parameterised test's name has one
    dir_ = fs::temp_directory_path() / ("hdrl-dqn-train-" + std::to_string(getpid()) + "-" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  // episodes.csv without its wall_seconds column.
  static std::string without_wall_time(const std::string& csv) {
    std::stringstream in(csv);
    std::string line;
    std::string result;
    while (std::getline(in, line)) result += line.substr(0, line.rfind(',')) + "\n";
    return result;
  }

  fs::path dir_;
};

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
                         ::testing::Values("ddqn", "tdqn", "bdqn"),
                         [](const auto& test) { return test.param; });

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

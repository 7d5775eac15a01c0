#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/command.hpp"
#include "../support/lines.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/test_names.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::lines_of;
using ::testing::Not;
using testing::run_hdrl;
using ::testing::StartsWith;

class TrainCommand : public testing::ScratchDirectoryTest {};

TEST_F(TrainCommand, SolveRuleStopsOnceEnoughEpisodesReachTheReturn) {
  // Every Chain episode returns at least 0, so the third episode completes the rule.
  const auto result = run_hdrl(
      "train --algo qhd --env Chain-10 --episodes 50 --solve-return 0 --solve-count 3 --out " +
      out());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto summary = nlohmann::json::parse(read(dir_ / "run" / "summary.json"));
  EXPECT_EQ(summary["episodes"], 3);
  EXPECT_EQ(summary["solved_episode"], 3);
  EXPECT_EQ(summary["solve_rule"]["count"], 3);
}

TEST_F(TrainCommand, SolveRuleUnmetRunsTheBudgetAndRecordsNull) {
  const auto result = run_hdrl(
      "train --algo qhd --env Chain-10 --episodes 4 --solve-return 11 --solve-count 1 --out " +
      out());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto summary = nlohmann::json::parse(read(dir_ / "run" / "summary.json"));
  EXPECT_EQ(summary["episodes"], 4);
  EXPECT_TRUE(summary["solved_episode"].is_null());
}

TEST_F(TrainCommand, SolveRuleNeedsBothPartsAndAPositiveCount) {
  const auto half =
      run_hdrl("train --algo qhd --env Chain-10 --episodes 4 --solve-count 2 --out " + out());
  EXPECT_NE(half.exit_code, 0);
  EXPECT_THAT(half.output, HasSubstr("--solve-return"));
  const auto zero = run_hdrl(
      "train --algo qhd --env Chain-10 --episodes 4 --solve-return 10 --solve-count 0 --out " +
      out());
  EXPECT_EQ(zero.exit_code, 1);
  EXPECT_THAT(zero.output, HasSubstr("--solve-count must be positive"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "episodes.csv"));
}

TEST_F(TrainCommand, WritesEpisodesCsvAndSummaryJson) {
  const auto result = run_hdrl(
      "train --algo bqhd --env CartPole-v1 --episodes 5 --seed 1 --set dim=256 --out " + out());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string csv = read(dir_ / "run" / "episodes.csv");
  EXPECT_TRUE(csv.starts_with("episode,return,length,total_steps,wall_seconds\n1,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  const auto summary = nlohmann::json::parse(read(dir_ / "run" / "summary.json"));
  for (const char* key : {"algo", "env", "seed", "episodes", "total_steps", "wall_seconds",
                          "steps_per_second", "mean_return_last20", "config"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["algo"], "bqhd");
  EXPECT_EQ(summary["episodes"], 5);
  EXPECT_EQ(summary["config"]["dim"], 256);
  EXPECT_EQ(summary["config"]["obs_scale"], nlohmann::json::parse("[2.0, 2.0, 20.0, 3.0]"));
  EXPECT_EQ(result.output.find('\r'), std::string::npos) << "progress noise on a pipe";
}

TEST_F(TrainCommand, NamesTheTaskDefaultsItStartsFromAndWhy) {
  const auto bqhd = run_hdrl(
      "train --algo bqhd --env CartPole-v1 --episodes 1 --set dim=64 --out " + out("bqhd"));
  ASSERT_EQ(bqhd.exit_code, 0) << bqhd.output;
  EXPECT_THAT(bqhd.output, HasSubstr("CartPole-v1 defaults for bqhd"));
  EXPECT_THAT(bqhd.output, HasSubstr("obs_scale=2,2,20,3: the pole angle"));
  EXPECT_THAT(bqhd.output, HasSubstr("prior_scale=150: "));

  const auto qhd =
      run_hdrl("train --algo qhd --env CartPole-v1 --episodes 1 --set dim=64 --out " + out("qhd"));
  ASSERT_EQ(qhd.exit_code, 0) << qhd.output;
  EXPECT_THAT(qhd.output, HasSubstr("obs_scale=2,2,20,3"));
  EXPECT_THAT(qhd.output, Not(HasSubstr("prior_scale=")));

  const auto chain =
      run_hdrl("train --algo bqhd --env Chain-30 --episodes 1 --out " + out("chain"));
  ASSERT_EQ(chain.exit_code, 0) << chain.output;
  EXPECT_THAT(chain.output, HasSubstr("Chain-30 defaults for bqhd"));
  EXPECT_THAT(chain.output, HasSubstr("learning_starts=20: "));
  EXPECT_THAT(chain.output, HasSubstr("learning_starts_unit=episodes: "));
  EXPECT_THAT(chain.output, Not(HasSubstr("learning_starts=700")));

  const auto car = run_hdrl(
      "train --algo bqhd --env MountainCar-v0 --episodes 1 --set dim=64 --out " + out("car"));
  ASSERT_EQ(car.exit_code, 0) << car.output;
  EXPECT_THAT(car.output, Not(HasSubstr("defaults for")));
}

TEST_F(TrainCommand, TakesConfigFileAndSetsInThatOrder) {
  const auto config = write_file("c.toml", "dim = 300\nprior_scale = 7.5\n");
  const auto result = run_hdrl("train --algo tqhd --env Chain-10 --steps 200 --config " + config +
                               " --set prior_scale=2 --out " + out());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto summary = nlohmann::json::parse(read(dir_ / "run" / "summary.json"));
  EXPECT_EQ(summary["config"]["dim"], 300);
  EXPECT_EQ(summary["config"]["prior_scale"], 2.0);
  EXPECT_EQ(summary["total_steps"], 200);
}

TEST_F(TrainCommand, IsBitForBitRepeatableForTheSameSeed) {
  for (const char* algo : {"qhd", "tqhd", "bqhd"}) {
    const std::string args = std::string("train --algo ") + algo +
                             " --env CartPole-v1 --steps 1500 --seed 5 --set dim=256 --out ";
    ASSERT_EQ(run_hdrl(args + out(std::string(algo) + "-a")).exit_code, 0);
    ASSERT_EQ(run_hdrl(args + out(std::string(algo) + "-b")).exit_code, 0);
    const auto first = without_wall_time(read(dir_ / (std::string(algo) + "-a") / "episodes.csv"));
    const auto second = without_wall_time(read(dir_ / (std::string(algo) + "-b") / "episodes.csv"));
    EXPECT_GT(std::count(first.begin(), first.end(), '\n'), 5) << algo;
    EXPECT_EQ(first, second) << algo;
  }
}

TEST_F(TrainCommand, RefusesToOverwriteARunUnlessAsked) {
  const std::string args =
      "train --algo bqhd --env Chain-10 --episodes 2 --set dim=64 --out " + out();
  ASSERT_EQ(run_hdrl(args).exit_code, 0);
  const std::string before = read(dir_ / "run" / "episodes.csv");
  const auto again = run_hdrl(args);
  EXPECT_NE(again.exit_code, 0);
  EXPECT_THAT(again.output, HasSubstr("already holds a run"));
  EXPECT_EQ(read(dir_ / "run" / "episodes.csv"), before);
  EXPECT_EQ(run_hdrl(args + " --overwrite").exit_code, 0);
}

TEST_F(TrainCommand, EvaluatesGreedilyOnTheSideWithoutChangingTraining) {
  const std::string run = "train --algo bqhd --env CartPole-v1 --steps 600 --seed 3 --set dim=256";
  ASSERT_EQ(run_hdrl(run + " --out " + out("plain")).exit_code, 0);
  const auto evaluated =
      run_hdrl(run + " --eval-every 200 --eval-episodes 2 --out " + out("evaluated"));
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.output;
  EXPECT_THAT(evaluated.output, HasSubstr("greedy evaluation (2 episodes every 200 steps)"));
  EXPECT_EQ(without_wall_time(read(dir_ / "evaluated" / "episodes.csv")),
            without_wall_time(read(dir_ / "plain" / "episodes.csv")));
  const std::string evaluations = read(dir_ / "evaluated" / "evaluations.csv");
  EXPECT_TRUE(
      evaluations.starts_with("total_steps,episodes,mean_return,min_return,max_return\n200,"))
      << evaluations;
  EXPECT_EQ(std::count(evaluations.begin(), evaluations.end(), '\n'), 4);  // 200, 400, 600
  const auto summary = nlohmann::json::parse(read(dir_ / "evaluated" / "summary.json"));
  EXPECT_EQ(summary["evaluation"]["every_steps"], 200);
  EXPECT_EQ(summary["evaluation"]["last"]["total_steps"], 600);
  EXPECT_FALSE(fs::exists(dir_ / "plain" / "evaluations.csv"));
  // The same seed evaluates the same: evaluation is as deterministic as training.
  ASSERT_EQ(run_hdrl(run + " --eval-every 200 --eval-episodes 2 --out " + out("again")).exit_code,
            0);
  EXPECT_EQ(read(dir_ / "again" / "evaluations.csv"), evaluations);
}

struct BadInput {
  const char* name;
  const char* arguments;
  const char* message;
};

void PrintTo(const BadInput& input, std::ostream* out) {
  *out << input.name << ": hdrl " << input.arguments << " (expects \"" << input.message << "\")";
}

class TrainCommandRejects : public TrainCommand, public ::testing::WithParamInterface<BadInput> {};

TEST_P(TrainCommandRejects, BadInputWithOneClearMessage) {
  std::string arguments = GetParam().arguments;
  const auto at = arguments.find("{dir}");
  if (at != std::string::npos) arguments.replace(at, 5, dir_.string());
  const auto result = run_hdrl(arguments);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr(GetParam().message));
  EXPECT_THAT(result.output, Not(HasSubstr("internal error")));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "episodes.csv")) << "wrote a run for bad input";
}

constexpr const char* kOk = "--env CartPole-v1 --episodes 2 --out {dir}/run";

INSTANTIATE_TEST_SUITE_P(
    BadInput, TrainCommandRejects,
    ::testing::Values(
        BadInput{"UnknownVerb", "frobnicate", "frobnicate"},
        BadInput{"UnknownFlag",
                 "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --frob 1",
                 "--frob"},
        BadInput{"UnknownAlgo", "train --algo dqn9 --env CartPole-v1 --episodes 2 --out {dir}/run",
                 "unknown algorithm 'dqn9'"},
        BadInput{"UnknownEnv", "train --algo bqhd --env Pong-v5 --episodes 2 --out {dir}/run",
                 "Pong-v5"},
        BadInput{"NegativeEpisodes",
                 "train --algo bqhd --env CartPole-v1 --episodes -3 --out {dir}/run",
                 "--episodes must be positive"},
        BadInput{"NoLimit", "train --algo bqhd --env CartPole-v1 --out {dir}/run",
                 "--episodes N or --steps N"},
        BadInput{"DimZero",
                 "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --set dim=0",
                 "'dim' = 0 is outside"},
        BadInput{
            "MaskProbZero",
            "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --set mask_prob=0",
            "'mask_prob' = 0 is outside (0, 1]"},
        BadInput{
            "MaskProbAboveOne",
            "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --set mask_prob=1.2",
            "'mask_prob' = 1.2"},
        BadInput{
            "NegativePriorScale",
            "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --set prior_scale=-1",
            "'prior_scale' = -1"},
        BadInput{
            "UnknownConfigKey",
            "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --set colour=red",
            "unknown config key 'colour'"},
        BadInput{"MissingConfigFile",
                 "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --config "
                 "{dir}/none.toml",
                 "does not exist"},
        BadInput{
            "ObsScaleOfWrongLength",
            "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --set obs_scale=1,2",
            "obs_scale has 2 values but the observation has 4"},
        BadInput{"EvaluationPeriodZero",
                 "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --eval-every 0",
                 "--eval-every must be positive"},
        BadInput{"EvaluationWithoutEpisodes",
                 "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --eval-every 5 "
                 "--eval-episodes 0",
                 "--eval-episodes must be positive"},
        BadInput{"EvaluationEpisodesWithoutPeriod",
                 "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run "
                 "--eval-episodes 3",
                 "--eval-episodes requires --eval-every"},
        BadInput{"CheckpointPeriodZero",
                 "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run "
                 "--checkpoint-every 0",
                 "--checkpoint-every must be positive"},
        BadInput{"NoAlgo", "train --env CartPole-v1 --episodes 2 --out {dir}/run",
                 "train needs --algo (or --resume DIR)"},
        BadInput{"ResumeWithSettings", "train --resume {dir}/run --episodes 3",
                 "--episodes excludes --resume"},
        BadInput{"ResumeWithoutCheckpoint", "train --resume {dir}/run",
                 "holds no checkpoint (checkpoint.hdrl is missing)"},
        BadInput{
            "MalformedEnvOpt",
            "train --algo bqhd --env CartPole-v1 --episodes 2 --out {dir}/run --env-opt novalue",
            "not of the form key=value"}),
    testing::NameMember());

TEST_F(TrainCommand, RejectsMalformedTomlNamingTheFile) {
  const auto config = write_file("bad.toml", "dim = = 3\n");
  std::string arguments = std::string("train --algo bqhd ") + kOk + " --config " + config;
  arguments.replace(arguments.find("{dir}"), 5, dir_.string());
  const auto result = run_hdrl(arguments);
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("bad.toml:1"));
  EXPECT_THAT(result.output, HasSubstr("malformed TOML"));
}

TEST(HdrlCommand, ReportsACommandLineErrorInOneLineWithTheUsageExitCode) {
  for (const char* arguments :
       {"train --algo bqhd --episodes abc", "train --frob", "frobnicate", ""}) {
    const auto result = run_hdrl(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments;
    ASSERT_EQ(lines_of(result.output).size(), 1u) << result.output;
    EXPECT_THAT(result.output, StartsWith("hdrl: error: ")) << arguments;
  }
  EXPECT_THAT(run_hdrl("train --algo bqhd --episodes abc").output, HasSubstr("--episodes = abc"));
}

TEST(HdrlCommand, HasHelpOnEveryVerb) {
  for (const char* verb : {"train", "rollout", "envs"}) {
    const auto result = run_hdrl(std::string(verb) + " --help");
    EXPECT_EQ(result.exit_code, 0) << verb;
    EXPECT_THAT(result.output, HasSubstr("Usage")) << verb;
  }
  EXPECT_THAT(run_hdrl("train --help").output, HasSubstr("mask_prob"));
}

}  // namespace
}  // namespace hdrl

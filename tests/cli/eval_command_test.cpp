#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/test_names.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using testing::run_hdrl;

class EvalCommand : public testing::ScratchDirectoryTest {
 protected:
  nlohmann::json summary(const std::string& name = "run") const {
    return nlohmann::json::parse(read(dir_ / name / "summary.json"));
  }
  std::string episodes_without_wall_time(const std::string& name) const {
    return without_wall_time(read(dir_ / name / "episodes.csv"));
  }
};

TEST_F(EvalCommand, HeuristicLandsTheLunarLanderAndRecordsTheRunAsTrainDoes) {
  const auto result = run_hdrl(
      "eval --policy heuristic --env LunarLander-v3 --episodes 10 --seed 0 --out " + out());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string csv = read(dir_ / "run" / "episodes.csv");
  EXPECT_TRUE(csv.starts_with("episode,return,length,total_steps,wall_seconds\n1,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 11);

  const auto run = summary();
  EXPECT_EQ(run["policy"], "heuristic");
  EXPECT_EQ(run["env"], "LunarLander-v3");
  EXPECT_EQ(run["seed"], 0);
  EXPECT_EQ(run["episodes"], 10);
  EXPECT_GT(run["mean_return"].get<double>(), 100.0);
  EXPECT_GT(run["std_return"].get<double>(), 0.0);
  EXPECT_LE(run["min_return"].get<double>(), run["mean_return"].get<double>());
  EXPECT_GE(run["max_return"].get<double>(), run["mean_return"].get<double>());
  EXPECT_GE(run["landed"].get<int>(), 5);
  EXPECT_EQ(run["terminated"].get<int>() + run["truncated"].get<int>(), 10);

  EXPECT_THAT(result.output, HasSubstr("heuristic on LunarLander-v3 (seed 0): 10 episodes"));
  EXPECT_THAT(
      result.output,
      HasSubstr(fmt::format("return: mean {:.2f}, std {:.2f}, min {:.2f}, max {:.2f}\n",
                            run["mean_return"].get<double>(), run["std_return"].get<double>(),
                            run["min_return"].get<double>(), run["max_return"].get<double>())));
  EXPECT_THAT(result.output, HasSubstr("landed (came to rest) in"));
  EXPECT_EQ(result.output.find('\r'), std::string::npos) << "progress noise on a pipe";
}

TEST_F(EvalCommand, RandomPolicyRunsOnAnyEnvironmentWithoutALandingCount) {
  for (const char* env : {"CartPole-v1", "Chain-10", "LunarLander-sparse"}) {
    SCOPED_TRACE(env);
    const auto result = run_hdrl(std::string("eval --policy random --env ") + env +
                                 " --episodes 3 --seed 2 --out " + out(env));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_EQ(summary(env)["episodes"], 3);
    EXPECT_EQ(summary(env).contains("landed"), std::string(env) == "LunarLander-sparse");
    EXPECT_THAT(result.output, MatchesRegex("(.|\n)*return: mean -?[0-9.]+, std [0-9.]+, min "
                                            "-?[0-9.]+, max -?[0-9.]+\n(.|\n)*"));
  }
}

TEST_F(EvalCommand, ReportsTheSampleStandardDeviationOfTheReturnsAsTheAggregatesDo) {
  const auto result =
      run_hdrl("eval --policy random --env CartPole-v1 --episodes 6 --seed 4 --out " + out());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::istringstream csv(read(dir_ / "run" / "episodes.csv"));
  std::string line;
  std::getline(csv, line);  // the header
  std::vector<double> returns;
  while (std::getline(csv, line)) returns.push_back(std::stod(line.substr(line.find(',') + 1)));
  ASSERT_EQ(returns.size(), 6U);
  const double mean = std::accumulate(returns.begin(), returns.end(), 0.0) / 6.0;
  double squares = 0.0;
  for (const double value : returns) squares += (value - mean) * (value - mean);
  EXPECT_NEAR(summary()["std_return"].get<double>(), std::sqrt(squares / 5.0), 1e-9);
}

TEST_F(EvalCommand, LeavesTheSpreadOfASingleEpisodeUndefined) {
  const auto result =
      run_hdrl("eval --policy random --env Chain-10 --episodes 1 --seed 0 --out " + out());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(summary()["std_return"].is_null());
  EXPECT_THAT(result.output, HasSubstr(", std n/a, "));
}

TEST_F(EvalCommand, IsBitForBitRepeatableForTheSameSeed) {
  for (const char* policy : {"heuristic", "random"}) {
    const std::string args = std::string("eval --policy ") + policy +
                             " --env LunarLander-v3 --episodes 5 --seed 3 --out ";
    ASSERT_EQ(run_hdrl(args + out(std::string(policy) + "-a")).exit_code, 0);
    ASSERT_EQ(run_hdrl(args + out(std::string(policy) + "-b")).exit_code, 0);
    EXPECT_EQ(episodes_without_wall_time(std::string(policy) + "-a"),
              episodes_without_wall_time(std::string(policy) + "-b"))
        << policy;
  }
}

TEST_F(EvalCommand, PassesEnvironmentOptionsThrough) {
  const std::string args =
      "eval --policy random --env LunarLander-v3 --episodes 2 --seed 1 --env-opt gravity=-2 ";
  ASSERT_EQ(run_hdrl(args + "--out " + out()).exit_code, 0);
  EXPECT_EQ(summary()["env_options"]["gravity"], "-2");
  ASSERT_EQ(run_hdrl("eval --policy random --env LunarLander-v3 --episodes 2 --seed 1 --out " +
                     out("default"))
                .exit_code,
            0);
  EXPECT_NE(episodes_without_wall_time("run"), episodes_without_wall_time("default"));
}

TEST_F(EvalCommand, RefusesToOverwriteARunUnlessAsked) {
  const std::string args = "eval --policy random --env Chain-10 --episodes 2 --out " + out();
  ASSERT_EQ(run_hdrl(args).exit_code, 0);
  const auto again = run_hdrl(args);
  EXPECT_NE(again.exit_code, 0);
  EXPECT_THAT(again.output, HasSubstr("already holds a run"));
  EXPECT_EQ(run_hdrl(args + " --overwrite").exit_code, 0);
}

struct BadEval {
  const char* name;
  const char* arguments;
  const char* message;
};

void PrintTo(const BadEval& input, std::ostream* out) {
  *out << input.name << ": hdrl eval " << input.arguments << " (expects \"" << input.message
       << "\")";
}

class EvalCommandRejects : public EvalCommand, public ::testing::WithParamInterface<BadEval> {};

TEST_P(EvalCommandRejects, BadInputWithOneClearMessageAndNoRun) {
  const auto result = run_hdrl(std::string("eval ") + GetParam().arguments + " --out " + out());
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr(GetParam().message));
  EXPECT_THAT(result.output, ::testing::Not(HasSubstr("internal error")));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "episodes.csv")) << "wrote a run for bad input";
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, EvalCommandRejects,
    ::testing::Values(
        BadEval{"HeuristicOffLunarLander", "--policy heuristic --env CartPole-v1 --episodes 2",
                "CartPole-v1 has no heuristic"},
        BadEval{"UnknownPolicy", "--policy greedy --env CartPole-v1 --episodes 2",
                "unknown policy 'greedy' (policies: heuristic, random)"},
        BadEval{"NoPolicy", "--env CartPole-v1 --episodes 2", "eval needs --policy"},
        BadEval{"MissingCheckpoint", "--checkpoint no-such-run --episodes 2",
                "holds no checkpoint (checkpoint.hdrl is missing)"},
        BadEval{"CheckpointWithPolicy",
                "--policy random --checkpoint no-such-run --env CartPole-v1 --episodes 2",
                "--policy excludes --checkpoint"},
        BadEval{"MemberWithoutCheckpoint",
                "--policy random --env CartPole-v1 --member 1 --episodes 2",
                "--member requires --checkpoint"},
        BadEval{"ZeroEpisodes", "--policy random --env CartPole-v1 --episodes 0",
                "--episodes must be positive, got 0"},
        BadEval{"UnknownEnv", "--policy random --env Pong-v5 --episodes 2",
                "unknown environment 'Pong-v5'"},
        BadEval{"BadEnvOption",
                "--policy heuristic --env LunarLander-v3 --episodes 2 --env-opt gravity=-20",
                "LunarLander-v3: option gravity=-20 is not between -12 and 0"},
        BadEval{"MalformedEnvOpt", "--policy random --env CartPole-v1 --episodes 2 --env-opt x",
                "not of the form key=value"}),
    testing::NameMember());

TEST(EvalHelp, NamesBothPolicies) {
  const auto result = run_hdrl("eval --help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("heuristic"));
  EXPECT_THAT(result.output, HasSubstr("random"));
}

}  // namespace
}  // namespace hdrl

// `hdrl rollout` and `hdrl envs`, run as the user runs them: the built binary, a shell pipe.

#include "hdrl/envs/rollout.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `hdrl <arguments>` with stdin from `input_path`.
CommandResult run_hdrl(const std::string& arguments, const std::string& input_path) {
  const std::string base = ::testing::TempDir() + "hdrl_cli_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string command = std::string("'") + HDRL_COMMAND + "' " + arguments + " < '" +
                              input_path + "' > '" + base + ".out' 2> '" + base + ".err'";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_file(base + ".out");
  result.err = read_file(base + ".err");
  return result;
}

std::string write_input(const std::string& text) {
  const std::string path = ::testing::TempDir() + "hdrl_cli_input_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::ofstream(path) << text;
  return path;
}

std::string golden(const std::string& file) {
  return std::string(HDRL_TEST_DATA_DIR) + "/golden/" + file;
}

std::string library_rollout(const std::string& env, const EnvOptions& options,
                            const std::string& input_path) {
  std::ifstream in(input_path);
  std::ostringstream out;
  run_rollout(env, options, in, out);
  return out.str();
}

TEST(RolloutCommand, PipesAGoldenFileToTheSameOutputAsTheLibrary) {
  // The library's output is checked against the recordings by the golden replay tests.
  for (const char* env : {"CartPole-v1", "MountainCar-v0"}) {
    SCOPED_TRACE(env);
    const std::string input =
        golden(env == std::string("CartPole-v1") ? "cartpole.jsonl" : "mountaincar.jsonl");
    const CommandResult run = run_hdrl(std::string("rollout --env ") + env, input);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 10);
    EXPECT_EQ(run.out, library_rollout(env, {}, input));
  }
}

TEST(RolloutCommand, PassesRepeatedEnvOptionsToTheEnvironment) {
  const std::string input = write_input(R"({"seed": 4, "steps": [{"action": 1}]})"
                                        "\n");
  const CommandResult run = run_hdrl(
      "rollout --env CartPole-v1 --env-opt sutton_barto_reward=true "
      "--env-opt 'kinematics_integrator=semi-implicit euler'",
      input);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, library_rollout("CartPole-v1",
                                     {{"sutton_barto_reward", "true"},
                                      {"kinematics_integrator", "semi-implicit euler"}},
                                     input));
  EXPECT_THAT(run.out, HasSubstr("\"reward\":0.0"));
}

TEST(RolloutCommand, AMalformedLineExitsNonZeroNamingItAfterWritingEarlierLines) {
  const CommandResult run =
      run_hdrl("rollout --env CartPole-v1",
               write_input("{\"seed\": 1, \"steps\": [{\"action\": 0}]}\n{oops}\n"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("line 2: malformed JSON"));
  EXPECT_THAT(run.out, StartsWith("{\"initial_state\":"));
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1);
}

TEST(RolloutCommand, AnActionOutOfRangeExitsNonZeroNamingIt) {
  const CommandResult run = run_hdrl("rollout --env Chain-10",
                                     write_input("{\"seed\": 1, \"steps\": [{\"action\": 2}]}\n"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.err, HasSubstr("line 1: step 1: action 2 is outside Chain-10's action space"));
}

TEST(RolloutCommand, AMalformedEnvOptionOrUnknownEnvironmentIsAnError) {
  const std::string empty = write_input("");
  const CommandResult no_equals =
      run_hdrl("rollout --env CartPole-v1 --env-opt sutton_barto_reward", empty);
  EXPECT_NE(no_equals.exit_code, 0);
  EXPECT_THAT(no_equals.err, HasSubstr("sutton_barto_reward"));
  const CommandResult bad_value =
      run_hdrl("rollout --env Acrobot-v1 --env-opt book_or_nips=both", empty);
  EXPECT_NE(bad_value.exit_code, 0);
  EXPECT_THAT(bad_value.err, HasSubstr("book_or_nips=both"));
  const CommandResult unknown = run_hdrl("rollout --env Chain-1", empty);
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_THAT(unknown.err, HasSubstr("Chain-1"));
}

TEST(EnvsCommand, ListsEveryEnvironmentWithItsSizesAndTimeLimit) {
  const CommandResult run = run_hdrl("envs", write_input(""));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("time limit"));
  // The name column is as wide as the longest name, so the rows are matched up to the spacing.
  for (const char* row :
       {"CartPole-v1 +4 +2 +500", "CartPole-long +4 +2 +2000", "Acrobot-sparse +6 +3 +250",
        "MountainCar-v0 +2 +3 +200", "LunarLander-v3 +8 +4 +1000", "LunarLander-sparse +8 +4 +500",
        "Chain-N +N +2 +-", "DeepSea-N +N\\*N +2 +-"}) {
    EXPECT_THAT(run.out, ::testing::ContainsRegex(row));
  }
}

}  // namespace
}  // namespace hdrl

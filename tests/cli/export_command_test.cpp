// `hdrl export`: the C99 policy of an HDC agent and of a DQN compiles with warnings as errors and
// returns the library's action, float weights for float weights, and plays the agent's own
// episodes when loaded back by `hdrl eval --policy-library`; int8 weights agree on nearly every
// observation. (The int8 export's return against the float's, for an agent trained to the
// end, is measured by scripts/export_size_and_latency.sh.)

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "../support/command.hpp"
#include "../support/lines.hpp"
#include "../support/scratch_directory.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using testing::lines_of;
using testing::run_command;
using testing::run_hdrl;

// The C compiler of the machine hdrl runs on (tests/cli/CMakeLists.txt), as a user would call it.
constexpr const char* kCompileC = HDRL_C_COMPILER " -std=c99 -O2";

// Reads observations, one per line as HDRL_POLICY_OBSERVATION_SIZE numbers, and prints the
// exported policy's action for each.
constexpr const char* kDriver = R"(#include <stdio.h>
#include "hdrl_policy.h"
int main(void) {
  float observation[HDRL_POLICY_OBSERVATION_SIZE];
  for (;;) {
    int i;
    for (i = 0; i < HDRL_POLICY_OBSERVATION_SIZE; ++i) {
      if (scanf("%f", &observation[i]) != 1) return 0;
    }
    printf("%d\n", hdrl_policy_act(observation));
  }
}
)";

constexpr int kObservations = 10000;

struct TrainedAgent {
  const char* name;
  const char* train;  // `hdrl train`'s arguments beside --env and --out
};

void PrintTo(const TrainedAgent& agent, std::ostream* out) { *out << agent.name; }

class ExportCommand : public testing::ScratchDirectoryTest,
                      public ::testing::WithParamInterface<TrainedAgent> {
 protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    const auto trained =
        run_hdrl(fmt::format("train {} --env CartPole-v1 --out {}", GetParam().train, out("run")));
    ASSERT_EQ(trained.exit_code, 0) << trained.output;
    // CartPole states where the policy has work to do: within the episode's bounds.
    Pcg64 draws(11);
    std::string json_lines;
    std::string text_lines;
    for (int n = 0; n < kObservations; ++n) {
      const std::vector<float> observation{
          static_cast<float>(draws.uniform(-2.4, 2.4)), static_cast<float>(draws.uniform(-2, 2)),
          static_cast<float>(draws.uniform(-0.2, 0.2)), static_cast<float>(draws.uniform(-2, 2))};
      json_lines += fmt::format("[{}]\n", fmt::join(observation, ","));
      text_lines += fmt::format("{}\n", fmt::join(observation, " "));
    }
    write_file("observations.jsonl", json_lines);
    write_file("observations.txt", text_lines);
    write_file("driver.c", kDriver);
  }

  // Exports the run's policy into DIR/PRECISION and compiles it as a user would: a program
  // that reads observations, and a shared library for `hdrl eval --policy-library`.
  std::string export_policy(const std::string& precision) {
    const std::string directory = out(precision);
    const auto exported = run_hdrl("export --checkpoint " + out("run") + " --precision " +
                                   precision + " --out " + directory);
    EXPECT_EQ(exported.exit_code, 0) << exported.output;
    for (const char* build : {"{1}/driver.c {0}/hdrl_policy.c -lm -o {0}/policy",
                              "-shared -fPIC {0}/hdrl_policy.c -lm -o {0}/policy.so"}) {
      const auto compiled = run_command(
          fmt::format(fmt::runtime(std::string(kCompileC) + " -Wall -Werror -I{0} " + build),
                      directory, dir_.string()));
      EXPECT_EQ(compiled.exit_code, 0) << compiled.output;
    }
    return directory;
  }

  std::vector<std::string> exported_actions(const std::string& precision) {
    return lines_of(
        run_command(export_policy(precision) + "/policy", (dir_ / "observations.txt").string())
            .output);
  }
  std::vector<std::string> library_actions() {
    return lines_of(
        run_hdrl("act --checkpoint " + out("run"), (dir_ / "observations.jsonl").string()).output);
  }

  // The episodes.csv of 100 CartPole-long episodes of `policy` ("--checkpoint DIR" or
  // "--policy-library FILE"), wall time (the last column) left out.
  std::vector<std::string> evaluated_episodes(const std::string& policy, const std::string& name) {
    const auto evaluated = run_hdrl(fmt::format(
        "eval {} --env CartPole-long --episodes 100 --seed 5 --out {}", policy, out(name)));
    EXPECT_EQ(evaluated.exit_code, 0) << evaluated.output;
    std::vector<std::string> rows;
    std::ifstream csv(dir_ / name / "episodes.csv");
    for (std::string row; std::getline(csv, row);) rows.push_back(row.substr(0, row.rfind(',')));
    return rows;
  }
};

TEST_P(ExportCommand, AFloatExportReturnsTheLibrarysActionOnEveryObservation) {
  const std::vector<std::string> library = library_actions();
  ASSERT_EQ(library.size(), static_cast<std::size_t>(kObservations));
  EXPECT_EQ(exported_actions("f32"), library);
}

TEST_P(ExportCommand, AnInt8ExportAgreesWithTheLibraryOnNearlyEveryObservation) {
  const std::vector<std::string> library = library_actions();
  const std::vector<std::string> int8 = exported_actions("int8");
  ASSERT_EQ(int8.size(), library.size());
  int agree = 0;
  for (std::size_t n = 0; n < library.size(); ++n) agree += int8[n] == library[n] ? 1 : 0;
  const double rate = static_cast<double>(agree) / static_cast<double>(library.size());
  RecordProperty("int8_agreement", fmt::format("{:.4f}", rate));
  EXPECT_GT(rate, 0.98);
}

TEST_P(ExportCommand, AFloatExportEvaluatedAsALibraryPlaysTheAgentsEpisodes) {
  const std::string library = export_policy("f32") + "/policy.so";
  EXPECT_EQ(evaluated_episodes("--policy-library " + library, "exported"),
            evaluated_episodes("--checkpoint " + out("run"), "agent"));
}

// The DQNs where this build has them (configured with HDRL_WITH_TORCH).
std::vector<TrainedAgent> trained_agents() {
  std::vector<TrainedAgent> agents{{"Bqhd", "--algo bqhd --episodes 40 --seed 2 --set dim=512"}};
  if (HDRL_WITH_TORCH) {
    agents.push_back({"BdqnWithPrior", "--algo bdqn --episodes 25 --seed 2 --set prior_scale=3"});
    agents.push_back({"Ddqn", "--algo ddqn --episodes 40 --seed 2"});
  }
  return agents;
}

INSTANTIATE_TEST_SUITE_P(Agents, ExportCommand, ::testing::ValuesIn(trained_agents()),
                         [](const auto& test) { return std::string(test.param.name); });

class ExportErrors : public testing::ScratchDirectoryTest {};

TEST_F(ExportErrors, NameAMemberOutsideTheEnsembleAnUnknownPrecisionAndAPolicyOfTheWrongShape) {
  ASSERT_EQ(
      run_hdrl("train --algo bqhd --env CartPole-v1 --episodes 2 --set dim=64 --out " + out("run"))
          .exit_code,
      0);
  const auto member =
      run_hdrl("export --checkpoint " + out("run") + " --member 10 --out " + out("member"));
  EXPECT_EQ(member.exit_code, 1);
  EXPECT_THAT(member.output, HasSubstr("sub-model 10 is outside the ensemble's 0..9"));
  const auto precision =
      run_hdrl("export --checkpoint " + out("run") + " --precision int4 --out " + out("int4"));
  EXPECT_NE(precision.exit_code, 0);
  EXPECT_THAT(precision.output, HasSubstr("int4"));

  ASSERT_EQ(run_hdrl("export --checkpoint " + out("run") + " --out " + out("c")).exit_code, 0);
  ASSERT_EQ(run_command(fmt::format("{0} -shared -fPIC {1}/hdrl_policy.c -lm -o {1}/policy.so",
                                    kCompileC, out("c")))
                .exit_code,
            0);
  const auto wrong_env = run_hdrl("eval --policy-library " + out("c") +
                                  "/policy.so --env Acrobot-v1 --episodes 1 --out " + out("e"));
  EXPECT_EQ(wrong_env.exit_code, 1);
  EXPECT_THAT(wrong_env.output, HasSubstr("takes 4 observation values and chooses among 2 actions; "
                                          "the environment has 6 and 3"));
  const auto not_a_library =
      run_hdrl("eval --policy-library " + out("c") +
               "/hdrl_policy.c --env CartPole-v1 --episodes 1 --out " + out("e2"));
  EXPECT_EQ(not_a_library.exit_code, 1);
  EXPECT_THAT(not_a_library.output, HasSubstr("cannot load"));
}

}  // namespace
}  // namespace hdrl

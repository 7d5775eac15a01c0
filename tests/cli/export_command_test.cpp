// `hdrl export`: the C99 policy compiles with warnings as errors and returns the library's
// action, float model for float model; the int8 model agrees on nearly every observation.

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

class ExportCommand : public testing::ScratchDirectoryTest {
 protected:
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    ASSERT_EQ(run_hdrl("train --algo bqhd --env CartPole-v1 --episodes 40 --seed 2 --set dim=512 "
                       "--out " +
                       out("run"))
                  .exit_code,
              0);
    // CartPole states where the policy has work to do: within the episode's bounds.
    Pcg64 draws(11);
    for (int n = 0; n < kObservations; ++n) {
      const std::vector<float> observation{
          static_cast<float>(draws.uniform(-2.4, 2.4)), static_cast<float>(draws.uniform(-2, 2)),
          static_cast<float>(draws.uniform(-0.2, 0.2)), static_cast<float>(draws.uniform(-2, 2))};
      json_lines_ += fmt::format("[{}]\n", fmt::join(observation, ","));
      text_lines_ += fmt::format("{}\n", fmt::join(observation, " "));
    }
    write_file("observations.jsonl", json_lines_);
    write_file("observations.txt", text_lines_);
    write_file("driver.c", kDriver);
  }

  // The exported policy's actions on the observations, compiled as a user would.
  std::vector<std::string> exported_actions(const std::string& precision) {
    const std::string directory = out(precision);
    const auto exported = run_hdrl("export --checkpoint " + out("run") + " --precision " +
                                   precision + " --out " + directory);
    EXPECT_EQ(exported.exit_code, 0) << exported.output;
    const auto compiled = run_command(fmt::format(
        "cc -std=c99 -O2 -Wall -Werror -I{0} {1}/driver.c {0}/hdrl_policy.c -lm -o {0}/policy",
        directory, dir_.string()));
    EXPECT_EQ(compiled.exit_code, 0) << compiled.output;
    return lines_of(
        run_command(directory + "/policy", (dir_ / "observations.txt").string()).output);
  }
  std::vector<std::string> library_actions() {
    return lines_of(
        run_hdrl("act --checkpoint " + out("run"), (dir_ / "observations.jsonl").string()).output);
  }

  std::string json_lines_;
  std::string text_lines_;
};

TEST_F(ExportCommand, AFloatExportReturnsTheLibrarysActionOnEveryObservation) {
  const std::vector<std::string> library = library_actions();
  ASSERT_EQ(library.size(), static_cast<std::size_t>(kObservations));
  EXPECT_EQ(exported_actions("f32"), library);
}

TEST_F(ExportCommand, AnInt8ExportAgreesWithTheLibraryOnNearlyEveryObservation) {
  const std::vector<std::string> library = library_actions();
  const std::vector<std::string> int8 = exported_actions("int8");
  ASSERT_EQ(int8.size(), library.size());
  int agree = 0;
  for (std::size_t n = 0; n < library.size(); ++n) agree += int8[n] == library[n] ? 1 : 0;
  const double rate = static_cast<double>(agree) / static_cast<double>(library.size());
  RecordProperty("int8_agreement", fmt::format("{:.4f}", rate));
  EXPECT_GT(rate, 0.98);
}

TEST_F(ExportCommand, NamesAMemberOutsideTheEnsembleAnUnknownPrecisionAndADqn) {
  const auto member =
      run_hdrl("export --checkpoint " + out("run") + " --member 10 --out " + out("member"));
  EXPECT_EQ(member.exit_code, 1);
  EXPECT_THAT(member.output, HasSubstr("sub-model 10 is outside the ensemble's 0..9"));
  const auto precision =
      run_hdrl("export --checkpoint " + out("run") + " --precision int4 --out " + out("int4"));
  EXPECT_NE(precision.exit_code, 0);
  EXPECT_THAT(precision.output, HasSubstr("int4"));
  ASSERT_EQ(
      run_hdrl("train --algo ddqn --env CartPole-v1 --episodes 2 --out " + out("ddqn")).exit_code,
      0);
  const auto dqn = run_hdrl("export --checkpoint " + out("ddqn") + " --out " + out("ddqn-c"));
  EXPECT_EQ(dqn.exit_code, 1);
  EXPECT_THAT(dqn.output, HasSubstr("only the HDC agents (qhd, tqhd, bqhd) export to C"));
}

}  // namespace
}  // namespace hdrl

// HDRL_KERNELS as the command sees it: --version names the kernel path in use, a narrower path
// can be asked for, and a path that cannot be had is one error line and a failed exit.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "../support/command.hpp"
#include "hdrl/hdc/kernels.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using testing::run_command;
using testing::run_hdrl;

testing::CommandResult version_with_kernels(const std::string& requested) {
  return run_command("HDRL_KERNELS=" + requested + " '" + HDRL_COMMAND + "' --version");
}

TEST(KernelChoiceCommand, VersionNamesTheWidestPathTheCpuRuns) {
  const auto result = run_hdrl("--version");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("(kernels: " + std::string(supported_kernels().back()->name) + ")"));
}

TEST(KernelChoiceCommand, RunsTheNarrowerPathItIsAskedFor) {
  const std::string baseline(supported_kernels().front()->name);
  const auto result = version_with_kernels(baseline);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("(kernels: " + baseline + ")"));
}

TEST(KernelChoiceCommand, RefusesAnUnknownPathInOneLine) {
  const auto result = version_with_kernels("avx1024");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              ::testing::MatchesRegex("hdrl: error: HDRL_KERNELS=avx1024 names no kernel path of "
                                      "this build \\(paths: [a-z0-9, ]+\\)\n"));
}

}  // namespace
}  // namespace hdrl

// hdrl installed and used from outside: the tests install this build tree once into a scratch
// prefix and build other projects against it, with CMake's find_package and with pkg-config.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../support/command.hpp"
#include "hdrl/envs/registry.hpp"

namespace hdrl::testing {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& path) {
  // Appended, not '+'-joined: g++ 12 warns falsely (-Wrestrict) on "'" + string + "'".
  std::string text = "'";
  text.append(path.string()).append("'");
  return text;
}

class InstalledPackage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = fs::temp_directory_path() / ("hdrl-package-" + std::to_string(getpid()));
    fs::remove_all(scratch_);
    install_ = run_command(std::string(HDRL_CMAKE_COMMAND) + " --install " +
                           quoted(HDRL_BUILD_DIR) + " --prefix " + quoted(prefix()));
  }
  static void TearDownTestSuite() { fs::remove_all(scratch_); }

  void SetUp() override { ASSERT_EQ(install_.exit_code, 0) << install_.output; }

  static fs::path prefix() { return scratch_ / "prefix"; }
  // The flags this build was made with, for a project that links its libraries.
  static std::string compiler_settings() {
    return std::string(" -DCMAKE_CXX_COMPILER=") + HDRL_CXX_COMPILER +
           " '-DCMAKE_CXX_FLAGS=" + HDRL_CXX_FLAGS +
           "' '-DCMAKE_EXE_LINKER_FLAGS=" + HDRL_EXE_LINKER_FLAGS + "'";
  }

  static fs::path scratch_;
  static CommandResult install_;
};

fs::path InstalledPackage::scratch_;
CommandResult InstalledPackage::install_;

TEST_F(InstalledPackage, LetsAProjectOfItsOwnFindItAndTrainBqhdOnItsOwnEnvironment) {
  const fs::path build = scratch_ / "downstream";
  const CommandResult configure = run_command(
      std::string(HDRL_CMAKE_COMMAND) + " -S " +
      quoted(fs::path(HDRL_SOURCE_DIR) / "examples" / "downstream") + " -B " + quoted(build) +
      " -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=" + quoted(prefix()) + compiler_settings());
  ASSERT_EQ(configure.exit_code, 0) << configure.output;
  const CommandResult compile =
      run_command(std::string(HDRL_CMAKE_COMMAND) + " --build " + quoted(build));
  ASSERT_EQ(compile.exit_code, 0) << compile.output;

  const CommandResult run = run_command(quoted(build / "corridor"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string label = "final 20-episode average return: ";
  const std::size_t found = run.output.find(label);
  ASSERT_NE(found, std::string::npos) << run.output;
  // The corridor's best return is -7; a policy that never finds the end scores -30.
  EXPECT_GE(std::stod(run.output.substr(found + label.size())), -8.0) << run.output;
}

TEST_F(InstalledPackage, GivesPkgConfigTheFlagsThatBuildAProgramWithItsLibraries) {
  const fs::path source = scratch_ / "cartpole_steps.cpp";
  std::ofstream(source) << R"(#include <cstdio>
#include "hdrl/envs/registry.hpp"
int main() {
  auto env = hdrl::make_env("CartPole-v1");
  env->reset(0);
  int steps = 1;
  while (!env->step(1).terminated) ++steps;
  std::printf("steps %d\n", steps);
}
)";
  const std::string pkg_config =
      "PKG_CONFIG_PATH=" + quoted(prefix() / HDRL_INSTALL_LIBDIR / "pkgconfig") + " pkg-config";
  const fs::path program = scratch_ / "cartpole_steps";
  const CommandResult compile =
      run_command(std::string(HDRL_CXX_COMPILER) + " " + HDRL_CXX_FLAGS + " $(" + pkg_config +
                  " --cflags hdrl) " + quoted(source) + " -o " + quoted(program) + " " +
                  HDRL_EXE_LINKER_FLAGS + " $(" + pkg_config + " --libs hdrl)");
  ASSERT_EQ(compile.exit_code, 0) << compile.output;
  const CommandResult run = run_command(quoted(program));
  ASSERT_EQ(run.exit_code, 0) << run.output;

  // The same episode through this build's own libraries.
  auto env = make_env("CartPole-v1");
  env->reset(0);
  int steps = 1;
  while (!env->step(1).terminated) ++steps;
  EXPECT_EQ(run.output, "steps " + std::to_string(steps) + "\n");
}

TEST_F(InstalledPackage, PutsThePythonModuleWherePythonFindsItUnderThePrefix) {
  if (std::string(HDRL_PYTHON_MODULE_DIR).empty())
    GTEST_SKIP() << "this build has no Python module";
  const fs::path module_dir = prefix() / HDRL_PYTHON_MODULE_DIR;
  const CommandResult run = run_command(
      "PYTHONPATH=" + quoted(module_dir) + " " + HDRL_PYTHON +
      " -c \"import hdrl; print(hdrl.__file__); "
      "print(' '.join(f'{v:.6f}' for v in hdrl.make_env('CartPole-v1').reset(seed=0)[0]))\"");
  ASSERT_EQ(run.exit_code, 0) << run.output;

  // The installed module, not the build tree's, and the library's own first observation.
  std::string expected = module_dir.string() + "/hdrl.";
  EXPECT_EQ(run.output.rfind(expected, 0), 0U) << run.output;
  auto env = make_env("CartPole-v1");
  std::string first;
  for (const float value : env->reset(0))
    first += fmt::format("{}{:.6f}", first.empty() ? "" : " ", value);
  EXPECT_NE(run.output.find("\n" + first + "\n"), std::string::npos) << run.output;
}

// Debug information records the sources' paths by design; a release build's files hold none.
TEST_F(InstalledPackage, KeepsNoPathOfTheSourceOrBuildTreeInAnyInstalledFile) {
  if (HDRL_BUILD_HAS_DEBUG_INFO) GTEST_SKIP() << "this build's libraries carry debug information";
  // The build tree is inside the source tree in every preset; both are checked.
  for (const std::string& tree : {std::string(HDRL_SOURCE_DIR), std::string(HDRL_BUILD_DIR)}) {
    for (const auto& entry : fs::recursive_directory_iterator(prefix())) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes{std::istreambuf_iterator<char>(in), {}};
      EXPECT_EQ(bytes.find(tree), std::string::npos) << entry.path() << " holds " << tree;
    }
  }
}

}  // namespace
}  // namespace hdrl::testing

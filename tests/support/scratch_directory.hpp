#pragma once

// A fixture that gives each test an empty directory of its own, removed when the test ends, and
// reads back the files a run left there.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hdrl::testing {

class ScratchDirectoryTest : public ::testing::Test {
 protected:
  // The process id keeps apart the tests that CTest runs at once; the suite and test names keep
  // apart the tests of one executable.
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(test->test_suite_name()) + "-" + test->name();
    std::replace(name.begin(), name.end(), '/', '-');  // parameterised tests' names hold one
    dir_ =
        std::filesystem::temp_directory_path() / ("hdrl-" + std::to_string(getpid()) + "-" + name);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string out(const std::string& name = "run") const { return (dir_ / name).string(); }
  std::string write_file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  static std::string read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  // episodes.csv without its wall_seconds column: what reruns with the same seed must reproduce.
  static std::string without_wall_time(const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::string result;
    while (std::getline(in, line)) result += line.substr(0, line.rfind(',')) + "\n";
    return result;
  }

  std::filesystem::path dir_;
};

}  // namespace hdrl::testing

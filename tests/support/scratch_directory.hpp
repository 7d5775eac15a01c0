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
  // episodes.csv without its wall_seconds column, wherever its header puts it: what reruns with
  // the same seed must reproduce.
  static std::string without_wall_time(const std::string& csv) {
    const std::size_t wall = csv.substr(0, csv.find('\n')).find("wall_seconds");
    if (wall == std::string::npos) return csv;
    const auto column = std::count(csv.begin(), csv.begin() + static_cast<long>(wall), ',');
    auto without_column = [column](const std::string& line) {
      std::size_t start = 0;
      for (long c = 0; c < column; ++c) start = line.find(',', start) + 1;
      const std::size_t end = line.find(',', start);
      return end == std::string::npos ? line.substr(0, start - 1)
                                      : line.substr(0, start) + line.substr(end + 1);
    };
    std::istringstream in(csv);
    std::string result;
    for (std::string line; std::getline(in, line);) result += without_column(line) + "\n";
    return result;
  }

  std::filesystem::path dir_;
};

}  // namespace hdrl::testing

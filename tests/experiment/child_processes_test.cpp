// The scheduler of an experiment's child processes: no more than its jobs at once, in order,
// each child's exit code and output reported.

#include "hdrl/experiment/child_processes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "../support/scratch_directory.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

class ChildProcesses : public testing::ScratchDirectoryTest {
 protected:
  ChildCommand shell(const std::string& script, const std::string& log = "log.txt") const {
    return {"/bin/sh", {"-c", script}, dir_ / log};
  }
};

TEST_F(ChildProcesses, RunNoMoreThanTheJobsAtOnceAndStartInOrder) {
  const std::vector<ChildCommand> commands(7, shell("exit 0"));
  std::vector<std::size_t> started;
  std::size_t running = 0;
  std::size_t most_running = 0;
  std::size_t finished = 0;
  const ChildEvents events{
      .started =
          [&](std::size_t index) {
            started.push_back(index);
            most_running = std::max(most_running, ++running);
          },
      .finished =
          [&](std::size_t, int exit_code, double seconds) {
            --running;
            ++finished;
            EXPECT_EQ(exit_code, 0);
            EXPECT_GE(seconds, 0.0);
          },
      .tick = {},
  };
  run_children(commands, 3, events);
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(most_running, 3U) << "the first three start before any is waited for";
  EXPECT_EQ(finished, 7U);
}

TEST_F(ChildProcesses, ReportEachChildsExitCodeAndASignalAs128PlusIt) {
  const std::vector<ChildCommand> commands{shell("exit 3", "a.txt"), shell("exit 0", "b.txt"),
                                           shell("kill -KILL $$", "c.txt")};
  std::map<std::size_t, int> exit_codes;
  run_children(commands, 2,
               {.started = {},
                .finished = [&](std::size_t index, int code, double) { exit_codes[index] = code; },
                .tick = {}});
  EXPECT_EQ(exit_codes, (std::map<std::size_t, int>{{0, 3}, {1, 0}, {2, 128 + 9}}));
}

TEST_F(ChildProcesses, WriteEachChildsOutputAndErrorsToItsLog) {
  run_children({shell("echo to stdout; echo to stderr >&2")}, 1, {});
  EXPECT_EQ(read(dir_ / "log.txt"), "to stdout\nto stderr\n");
}

TEST_F(ChildProcesses, StartTheirLogAfreshUnlessToldToAppendToIt) {
  write_file("fresh.txt", "an earlier run\n");
  write_file("appended.txt", "an earlier run\n");
  ChildCommand appending = shell("echo this run", "appended.txt");
  appending.append_to_log = true;
  run_children({shell("echo this run", "fresh.txt"), appending}, 1, {});
  EXPECT_EQ(read(dir_ / "fresh.txt"), "this run\n");
  EXPECT_EQ(read(dir_ / "appended.txt"), "an earlier run\nthis run\n");
}

TEST_F(ChildProcesses, RefuseNonPositiveJobs) {
  try {
    run_children({shell("exit 0")}, 0, {});
    FAIL() << "ran with no jobs";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("--jobs must be positive, got 0"));
  }
}

TEST_F(ChildProcesses, NameAProgramThatCannotStart) {
  const ChildCommand missing{dir_ / "no-such-program", {}, dir_ / "log.txt"};
  try {
    run_children({missing}, 1, {});
    FAIL() << "started a program that does not exist";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot start '" + missing.program.string() + "'"));
  }
}

}  // namespace
}  // namespace hdrl

#pragma once

// Runs commands as child processes, at most `jobs` at a time, each with its output in a log
// file of its own: the experiment's trials are independent processes, so a crash, a kill or a
// LibTorch thread pool in one cannot disturb another.

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace hdrl {

struct ChildCommand {
  std::filesystem::path program;
  std::vector<std::string> arguments;  // without the program's name
  std::filesystem::path log;           // stdout and stderr
  bool append_to_log = false;          // false: the log is truncated at the start
};

struct ChildEvents {
  std::function<void(std::size_t index)> started;
  // exit_code is the child's exit status, or 128 + signal if a signal ended it.
  std::function<void(std::size_t index, int exit_code, double seconds)> finished;
  std::function<void()> tick;  // about four times a second while children run, if set
};

void run_children(const std::vector<ChildCommand>& commands, int jobs, const ChildEvents& events);

}  // namespace hdrl

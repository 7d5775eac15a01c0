#pragma once

// Runs a command (the built hdrl, a script) in a shell: what it printed and how it exited.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hdrl::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// A shell command line, its standard input from stdin_file (default: none).
inline CommandResult run_command(std::string command, const std::string& stdin_file = "") {
  command += stdin_file.empty() ? " < /dev/null" : " < '" + stdin_file + "'";
  command += " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t count = 0;
  while ((count = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), count);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline CommandResult run_hdrl(const std::string& arguments, const std::string& stdin_file = "") {
  return run_command(std::string("'") + HDRL_COMMAND + "' " + arguments, stdin_file);
}

}  // namespace hdrl::testing

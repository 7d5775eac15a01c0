#include "plot_script.hpp"

#include <fmt/format.h>

#include <cstdlib>

#include "hdrl/error.hpp"

namespace hdrl::cli {
namespace {

namespace fs = std::filesystem;

// A shell word that stands for `text` whatever it holds.
std::string shell_quoted(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted.append("'\\''");  // end the quote, an escaped quote, quote again
    } else {
      quoted.push_back(c);
    }
  }
  quoted.push_back('\'');
  return quoted;
}

}  // namespace

fs::path data_directory() {
  return (fs::read_symlink("/proc/self/exe").parent_path() / HDRL_DATA_FROM_BIN).lexically_normal();
}

void run_plot_script(std::string_view name, const std::vector<std::string>& arguments,
                     std::string_view otherwise) {
  const fs::path script = data_directory() / "scripts" / name;
  if (!fs::exists(script)) {
    throw Error(
        fmt::format("cannot plot: no plot script at {} (this hdrl was moved out of its "
                    "installation); {}",
                    script.string(), otherwise));
  }
  const char* configured = std::getenv("HDRL_PYTHON");
  std::string command = shell_quoted(configured ? configured : HDRL_PYTHON);
  command.append(" ").append(shell_quoted(script.string()));
  for (const std::string& argument : arguments) command.append(" ").append(shell_quoted(argument));
  if (std::system(command.c_str()) != 0) {
    throw Error(
        fmt::format("plotting failed ({}); it needs matplotlib (Debian: "
                    "python3-matplotlib): set HDRL_PYTHON to a python3 that has it. {}",
                    command, otherwise));
  }
}

}  // namespace hdrl::cli

#pragma once

// hdrl's pictures are drawn by matplotlib scripts, installed in share/hdrl/scripts beside the
// command (in the build tree, a link to the sources' scripts/).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hdrl::cli {

// share/hdrl of the installation (or build tree) this hdrl runs from.
std::filesystem::path data_directory();

// Runs the script share/hdrl/scripts/NAME with these arguments under a python3 that has
// matplotlib. Throws hdrl::Error when it is missing or fails, the message ending with
// `otherwise`: what the user has anyway, or can do instead.
void run_plot_script(std::string_view name, const std::vector<std::string>& arguments,
                     std::string_view otherwise);

}  // namespace hdrl::cli

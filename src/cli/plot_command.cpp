// hdrl plot DIR... --out FILE.png: the learning curves of runs and experiments side by side, drawn
// by share/hdrl/scripts/plot_runs.py; this verb checks what it is given before matplotlib starts.

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hdrl/error.hpp"
#include "plot_script.hpp"

namespace hdrl::cli {
namespace {

namespace fs = std::filesystem;

struct PlotArgs {
  std::vector<std::string> directories;
  std::string out;
};

void run(const PlotArgs& args) {
  for (const std::string& directory : args.directories) {
    if (!fs::is_regular_file(fs::path(directory) / "episodes.csv") &&
        !fs::is_directory(fs::path(directory) / "trials")) {
      throw Error(
          fmt::format("{} holds neither a run (episodes.csv, as hdrl train writes it) nor "
                      "an experiment (trials/, as hdrl experiment writes it)",
                      directory));
    }
  }
  const fs::path out(args.out);
  if (out.extension() != ".png") {
    throw Error(
        fmt::format("--out {}: the picture is a PNG file, its name ending in .png", args.out));
  }
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  std::vector<std::string> arguments{"--out", args.out};
  arguments.insert(arguments.end(), args.directories.begin(), args.directories.end());
  run_plot_script("plot_runs.py", arguments, "Nothing was drawn");
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  auto* cmd = app.add_subcommand(
      "plot", "Draw the learning curves of runs and experiments side by side, as one PNG");
  cmd->add_option("dirs", args->directories,
                  "Runs (directories of hdrl train) and experiments (of hdrl experiment)")
      ->required();
  cmd->add_option("--out", args->out, "The picture to write (FILE.png)")->required();
  cmd->footer(
      "Each curve is the 20-episode average of the return; an experiment's configurations show "
      "the mean over their seeds with a band of one standard deviation. One panel per "
      "environment.");
  cmd->callback([args] { run(*args); });
}

}  // namespace hdrl::cli

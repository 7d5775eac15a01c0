#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "hdrl/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hdrl: hyperdimensional reinforcement learning (QHD, TQHD, BQHD)", "hdrl"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every verb");
  hdrl::cli::add_train_command(app);
  hdrl::cli::add_rollout_command(app);
  hdrl::cli::add_envs_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const hdrl::Error& e) {
    std::cerr << "hdrl: error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hdrl: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}

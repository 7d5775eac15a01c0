#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "hdrl/error.hpp"
#include "hdrl/hdc/kernels.hpp"

namespace {

// CLI11 would report an unknown verb as a missing one; name it instead.
void reject_unknown_verb(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string verb = argv[1];
  std::string known;
  for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == verb) return;
    known += (known.empty() ? "" : ", ") + sub->get_name();
  }
  throw CLI::ValidationError("unknown verb '" + verb + "' (verbs: " + known + ")");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hdrl: hyperdimensional reinforcement learning (QHD, TQHD, BQHD)", "hdrl"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every verb");
  app.set_version_flag("--version", [] {
    return fmt::format("hdrl {} (kernels: {})", HDRL_VERSION, hdrl::kernels().name);
  });
  hdrl::cli::add_train_command(app);
  hdrl::cli::add_rollout_command(app);
  hdrl::cli::add_envs_command(app);
  hdrl::cli::add_eval_command(app);
  hdrl::cli::add_act_command(app);
  hdrl::cli::add_export_command(app);
  hdrl::cli::add_experiment_command(app);
  hdrl::cli::add_plot_command(app);
  hdrl::cli::add_render_command(app);
  hdrl::cli::add_bench_command(app);
  try {
    hdrl::kernels();  // a bad HDRL_KERNELS is named before any work starts
    reject_unknown_verb(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own report is two lines and an exit code of its numbering; give the one line
    // every other bad input gets, and the usage exit code of POSIX tools.
    std::cerr << "hdrl: error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const hdrl::Error& e) {
    std::cerr << "hdrl: error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hdrl: internal error: " << e.what() << '\n';
    return 3;
  }
  return 0;
}

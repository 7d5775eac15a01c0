#pragma once

// Each verb of the hdrl command lives in its own file and registers itself on the app.

#include <CLI/CLI.hpp>

namespace hdrl::cli {

void add_train_command(CLI::App& app);
void add_rollout_command(CLI::App& app);
void add_envs_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_act_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_bench_command(CLI::App& app);

}  // namespace hdrl::cli

// hdrl export: a trained run's greedy policy as C99 source, for boards without C++.

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "hdrl/error.hpp"
#include "hdrl/export/c_policy.hpp"
#include "train_run.hpp"

namespace hdrl::cli {
namespace {

namespace fs = std::filesystem;

struct ExportArgs {
  std::string checkpoint;
  std::string out;
  ExportPrecision precision = ExportPrecision::f32;
  std::optional<int> member;
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw Error(fmt::format("cannot write '{}'", path.string()));
}

void run(const ExportArgs& args) {
  TrainedRun trained = load_trained_run(args.checkpoint);
  const auto& run = trained.run.args;
  const CPolicySource files = export_c_policy(
      *trained.agent,
      {.precision = args.precision,
       .member = args.member,
       .description = fmt::format(
           "{} on {}, seed {}, after {} episodes ({} steps){}", run.algo, run.env, run.seed,
           trained.checkpoint.progress.totals.episodes,
           trained.checkpoint.progress.totals.total_steps,
           args.member ? fmt::format(", sub-model {} alone", *args.member) : std::string())});
  std::error_code error;
  fs::create_directories(args.out, error);
  if (!fs::is_directory(args.out)) {
    throw Error(fmt::format("cannot create output directory '{}'", args.out));
  }
  write_file(fs::path(args.out) / "hdrl_policy.h", files.header);
  write_file(fs::path(args.out) / "hdrl_policy.c", files.source);
  std::cout << fmt::format("wrote {0}/hdrl_policy.h and {0}/hdrl_policy.c ({1} bytes of source)\n",
                           args.out, files.header.size() + files.source.size());
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* command = app.add_subcommand(
      "export",
      "Write a trained agent's greedy policy as C99 (hdrl_policy.h, hdrl_policy.c) that "
      "needs only libm: int hdrl_policy_act(const float *observation)");
  command->add_option("--checkpoint", args->checkpoint, "A training run's directory")->required();
  command->add_option("--out", args->out, "Directory for hdrl_policy.h and hdrl_policy.c")
      ->required();
  const std::map<std::string, ExportPrecision> precisions{{"f32", ExportPrecision::f32},
                                                          {"int8", ExportPrecision::int8}};
  command
      ->add_option("--precision", args->precision,
                   "Model storage: f32, or int8 with one scale per row")
      ->transform(CLI::CheckedTransformer(precisions, CLI::ignore_case))
      ->capture_default_str();
  command->add_option("--member", args->member,
                      "Sub-model I of the ensemble acts alone, instead of the vote");
  command->callback([args] { run(*args); });
}

}  // namespace hdrl::cli

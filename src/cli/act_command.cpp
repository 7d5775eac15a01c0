// hdrl act: a trained agent's greedy policy as a filter, for using it from any other program.

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "hdrl/run/act_on_lines.hpp"
#include "hdrl/run/greedy_policy.hpp"
#include "train_run.hpp"

namespace hdrl::cli {

void add_act_command(CLI::App& app) {
  struct Arguments {
    std::string checkpoint;
    std::optional<int> member;
  };
  auto arguments = std::make_shared<Arguments>();
  auto* command = app.add_subcommand(
      "act",
      "Act with a trained agent: reads observations on stdin, one JSON array per line, and writes "
      "its greedy action (an ensemble's majority vote) for each, one per line");
  command->add_option("--checkpoint", arguments->checkpoint, "A training run's directory")
      ->required();
  command->add_option("--member", arguments->member,
                      "Sub-model I of the ensemble acts alone, instead of the vote");
  command->callback([arguments] {
    TrainedRun trained = load_trained_run(arguments->checkpoint);
    const std::size_t observation_size = trained.env->observation_space().size();
    GreedyPolicy policy(std::move(trained.agent), arguments->member);
    act_on_lines(policy, observation_size, std::cin, std::cout);
  });
}

}  // namespace hdrl::cli

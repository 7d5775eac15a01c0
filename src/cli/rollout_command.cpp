#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "env_options.hpp"
#include "hdrl/envs/rollout.hpp"

namespace hdrl::cli {

void add_rollout_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "rollout",
      "Replay action sequences: reads JSON lines {\"seed\", \"initial_state\" (optional), "
      "\"steps\": [{\"action\"}, ...]} on stdin and writes each episode's observations, states, "
      "rewards and flags as one JSON line on stdout");
  struct Arguments {
    std::string env;
    std::vector<std::string> env_options;
  };
  auto arguments = std::make_shared<Arguments>();
  command->add_option("--env", arguments->env, "Registered environment (see `hdrl envs`)")
      ->required();
  command
      ->add_option("--env-opt", arguments->env_options,
                   "Environment option key=value (repeatable), e.g. sutton_barto_reward=true")
      ->allow_extra_args(false);
  command->callback([arguments] {
    run_rollout(arguments->env, parse_env_options(arguments->env_options), std::cin, std::cout);
  });
}

}  // namespace hdrl::cli

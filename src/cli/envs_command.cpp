#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "hdrl/envs/registry.hpp"

namespace hdrl::cli {

void add_envs_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "envs",
      "List the registered environments with their observation size, action count and "
      "time limit");
  command->callback([] {
    const auto infos = registered_envs();
    std::size_t name_width = 4;
    for (const auto& info : infos) name_width = std::max(name_width, info.name.size());
    const std::string format =
        fmt::format("{{:<{}}}  {{:>3}}  {{:>7}}  {{:>10}}  {{}}\n", name_width);
    std::cout << fmt::format(fmt::runtime(format), "name", "obs", "actions", "time limit",
                             "description");
    for (const auto& info : infos) {
      // A family such as Chain-N has sizes that depend on N; its description says how.
      const std::string observation = info.observation_size == 0
                                          ? info.observation_size_in_n
                                          : std::to_string(info.observation_size);
      const std::string limit = info.time_limit ? std::to_string(*info.time_limit) : "-";
      std::cout << fmt::format(fmt::runtime(format), info.name, observation, info.action_count,
                               limit, info.description);
    }
  });
}

}  // namespace hdrl::cli

// make_dqn_agent in a build with LibTorch: loads the DQN plugin (see dqn_plugin.cpp) on first use,
// found as hdrl/plugin.hpp says.

#include <mutex>

#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/plugin.hpp"

namespace hdrl {
namespace {

using Factory = Agent* (*)(const Config&, int, int, std::uint64_t);

}  // namespace

bool dqn_agents_built() { return true; }

std::unique_ptr<Agent> make_dqn_agent(const Config& config, int observation_size, int action_count,
                                      std::uint64_t seed) {
  static std::once_flag loaded;
  static Factory factory = nullptr;
  std::call_once(loaded, [] {
    factory = reinterpret_cast<Factory>(load_plugin_entry({.what = "the DQN agents",
                                                           .file_name = HDRL_DQN_PLUGIN_NAME,
                                                           .path_variable = "HDRL_DQN_PLUGIN"},
                                                          "hdrl_make_dqn_agent"));
  });
  return std::unique_ptr<Agent>(factory(config, observation_size, action_count, seed));
}

}  // namespace hdrl

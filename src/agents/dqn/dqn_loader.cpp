// make_dqn_agent in a build with LibTorch: loads the DQN plugin (see dqn_plugin.cpp) on first use.
// No path of the build tree is compiled in, so that the same binaries work installed: a program
// finds the plugin through HDRL_DQN_PLUGIN, beside itself (the build tree's bin/), in the
// installed layout next to its bin/ (a moved installation), or where it was installed.

#include <dlfcn.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

using Factory = Agent* (*)(const Config&, int, int, std::uint64_t);

std::vector<fs::path> candidates() {
  if (const char* named = std::getenv("HDRL_DQN_PLUGIN")) return {fs::path(named)};
  std::vector<fs::path> paths;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    paths.push_back(executable.parent_path() / HDRL_DQN_PLUGIN_NAME);
    paths.push_back((executable.parent_path() / HDRL_DQN_PLUGIN_FROM_BIN / HDRL_DQN_PLUGIN_NAME)
                        .lexically_normal());
  }
  paths.push_back(fs::path(HDRL_DQN_PLUGIN_INSTALL_DIR) / HDRL_DQN_PLUGIN_NAME);
  return paths;
}

Factory load_factory() {
  const std::vector<fs::path> paths = candidates();
  std::string errors;
  for (const fs::path& path : paths) {
    if (!fs::exists(path)) continue;
    // Never closed: the agents it makes live in its code.
    void* plugin = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (plugin == nullptr) {
      errors += fmt::format("; {}", dlerror());
      continue;
    }
    if (void* entry = dlsym(plugin, "hdrl_make_dqn_agent")) return reinterpret_cast<Factory>(entry);
    errors += fmt::format("; {} has no hdrl_make_dqn_agent", path.string());
  }
  std::vector<std::string> looked;
  for (const fs::path& path : paths) looked.push_back(path.string());
  throw Error(
      fmt::format("cannot load the DQN agents: no usable {} at {} (set HDRL_DQN_PLUGIN "
                  "to the plugin's file){}",
                  HDRL_DQN_PLUGIN_NAME, fmt::join(looked, ", "), errors));
}

}  // namespace

bool dqn_agents_built() { return true; }

std::unique_ptr<Agent> make_dqn_agent(const Config& config, int observation_size, int action_count,
                                      std::uint64_t seed) {
  static std::once_flag loaded;
  static Factory factory = nullptr;
  std::call_once(loaded, [] { factory = load_factory(); });
  return std::unique_ptr<Agent>(factory(config, observation_size, action_count, seed));
}

}  // namespace hdrl

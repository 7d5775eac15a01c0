// make_dqn_agent in a build with LibTorch: loads the DQN plugin on first use (see dqn_plugin.cpp)
// from beside the running executable, else from where the build put it.

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>

#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using Factory = Agent* (*)(const Config&, int, int, std::uint64_t);

std::filesystem::path beside_executable() {
  std::error_code error;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : executable.parent_path() / HDRL_DQN_PLUGIN_NAME;
}

Factory load_factory() {
  std::string errors;
  for (const auto& path : {beside_executable(), std::filesystem::path(HDRL_DQN_PLUGIN_PATH)}) {
    if (path.empty() || !std::filesystem::exists(path)) continue;
    // Never closed: the agents it makes live in its code.
    void* plugin = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (plugin == nullptr) {
      errors += fmt::format("; {}", dlerror());
      continue;
    }
    if (void* entry = dlsym(plugin, "hdrl_make_dqn_agent")) return reinterpret_cast<Factory>(entry);
    errors += fmt::format("; {} has no hdrl_make_dqn_agent", path.string());
  }
  throw Error(fmt::format("cannot load the DQN agents ({} beside hdrl or at {}){}",
                          HDRL_DQN_PLUGIN_NAME, HDRL_DQN_PLUGIN_PATH, errors));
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

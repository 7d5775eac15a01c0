#include "hdrl/plugin.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> candidates(const PluginName& plugin) {
  if (const char* named = std::getenv(std::string(plugin.path_variable).c_str())) {
    return {fs::path(named)};
  }
  std::vector<fs::path> paths;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    paths.push_back(executable.parent_path() / plugin.file_name);
    paths.push_back(
        (executable.parent_path() / HDRL_PLUGINS_FROM_BIN / plugin.file_name).lexically_normal());
  }
  paths.push_back(fs::path(HDRL_PLUGINS_INSTALL_DIR) / plugin.file_name);
  return paths;
}

}  // namespace

void* load_plugin_entry(const PluginName& plugin, const char* symbol) {
  const std::vector<fs::path> paths = candidates(plugin);
  std::string errors;
  for (const fs::path& path : paths) {
    if (!fs::exists(path)) continue;
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      errors += fmt::format("; {}", dlerror());
      continue;
    }
    if (void* entry = dlsym(library, symbol)) return entry;
    errors += fmt::format("; {} has no {}", path.string(), symbol);
  }
  std::vector<std::string> looked;
  for (const fs::path& path : paths) looked.push_back(path.string());
  throw Error(fmt::format("cannot load {}: no usable {} at {} (set {} to the plugin's file){}",
                          plugin.what, plugin.file_name, fmt::join(looked, ", "),
                          plugin.path_variable, errors));
}

}  // namespace hdrl

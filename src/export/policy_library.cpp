#include "hdrl/export/policy_library.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

void* symbol(void* library, const std::string& path, const char* name) {
  void* found = dlsym(library, name);
  if (found == nullptr) {
    dlclose(library);
    throw Error(fmt::format("'{}' has no {}: not a policy from `hdrl export`", path, name));
  }
  return found;
}

}  // namespace

PolicyLibrary::PolicyLibrary(const std::string& path, int observation_size, int action_count)
    // RTLD_LOCAL: every export defines the same names, and two loaded side by side stay apart.
    : library_(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
  if (library_ == nullptr) throw Error(fmt::format("cannot load '{}': {}", path, dlerror()));
  const auto size =
      reinterpret_cast<int (*)()>(symbol(library_, path, "hdrl_policy_observation_size"));
  const auto actions =
      reinterpret_cast<int (*)()>(symbol(library_, path, "hdrl_policy_action_count"));
  act_ = reinterpret_cast<int (*)(const float*)>(symbol(library_, path, "hdrl_policy_act"));
  if (size() != observation_size || actions() != action_count) {
    const int exported_size = size();
    const int exported_actions = actions();
    dlclose(library_);
    throw Error(fmt::format(
        "'{}' takes {} observation values and chooses among {} actions; the environment has {} "
        "and {}",
        path, exported_size, exported_actions, observation_size, action_count));
  }
}

PolicyLibrary::~PolicyLibrary() { dlclose(library_); }

}  // namespace hdrl

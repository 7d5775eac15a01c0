#include "env_options.hpp"

#include <fmt/format.h>

#include "hdrl/error.hpp"

namespace hdrl::cli {

EnvOptions parse_env_options(const std::vector<std::string>& items) {
  EnvOptions options;
  for (const auto& item : items) {
    const auto equals = item.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw Error(fmt::format("--env-opt '{}' is not of the form key=value", item));
    }
    const std::string key = item.substr(0, equals);
    if (!options.emplace(key, item.substr(equals + 1)).second) {
      throw Error(fmt::format("--env-opt '{}' is given twice", key));
    }
  }
  return options;
}

}  // namespace hdrl::cli

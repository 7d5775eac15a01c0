#pragma once

// --env-opt key=value, shared by every verb that makes an environment.

#include <string>
#include <vector>

#include "hdrl/env.hpp"

namespace hdrl::cli {

// Throws hdrl::Error for an item that is not key=value or a key given twice.
EnvOptions parse_env_options(const std::vector<std::string>& items);

}  // namespace hdrl::cli

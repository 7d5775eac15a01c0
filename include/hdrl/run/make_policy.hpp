#pragma once

// The fixed (non-learning) policies that `hdrl eval` runs, by name. Which policy suits which
// environment is decided here, in the layer that sees both: agents never see environments.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hdrl/agent.hpp"

namespace hdrl {

// "heuristic" and "random".
std::vector<std::string> policy_names();

// The policy named `policy` for the registered environment `env_name`. Throws hdrl::Error for
// an unknown policy, or for "heuristic" on an environment other than LunarLander.
std::unique_ptr<Agent> make_policy(std::string_view policy, std::string_view env_name,
                                   int action_count, std::uint64_t seed);

}  // namespace hdrl

#pragma once

#include <cstdint>
#include <memory>
#include <string_view>

#include "hdrl/agent.hpp"
#include "hdrl/config.hpp"

namespace hdrl {

// The agent named by --algo, built from a complete config. Throws hdrl::Error for an unknown
// algorithm or an invalid config.
std::unique_ptr<Agent> make_agent(std::string_view algorithm, const Config& config,
                                  int observation_size, int action_count, std::uint64_t seed);

}  // namespace hdrl

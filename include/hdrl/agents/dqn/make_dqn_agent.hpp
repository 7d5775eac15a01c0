#pragma once

// The DQN baselines behind the Agent interface, in every build: a build configured with
// HDRL_WITH_TORCH=OFF has no LibTorch, and this factory then says so.

#include <cstdint>
#include <memory>

#include "hdrl/agent.hpp"
#include "hdrl/config.hpp"

namespace hdrl {

// A DQN agent built from a complete config (preset_for() one of dqn_algorithms() under it).
// Throws hdrl::Error for an invalid config, or when this build has no DQN agents.
std::unique_ptr<Agent> make_dqn_agent(const Config& config, int observation_size, int action_count,
                                      std::uint64_t seed);

// Whether this build has the DQN agents (configured with HDRL_WITH_TORCH=ON), so that a run of
// many trials can refuse them before the first one starts.
bool dqn_agents_built();

}  // namespace hdrl

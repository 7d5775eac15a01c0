#pragma once

// An agent on its own as a file, in the checkpoint format (hdrl/run/checkpoint_file.hpp): the
// header records what the agent was made from (algorithm, config, sizes, seed), the body is its
// state as Agent::save writes it, so that loading makes the same agent and restores it.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "hdrl/agent.hpp"
#include "hdrl/config.hpp"

namespace hdrl::python {

struct AgentSpec {
  std::string algo;
  Config config;
  int observation_size = 0;
  int action_count = 0;
  std::uint64_t seed = 0;
};

// Throws hdrl::Error for an unknown algorithm or an invalid config.
std::unique_ptr<Agent> make_agent_from(const AgentSpec& spec);

// Throws hdrl::Error if the file cannot be written; `path` then holds what it held before.
void save_agent_file(const std::filesystem::path& path, const AgentSpec& spec, const Agent& agent);

struct LoadedAgent {
  AgentSpec spec;
  std::unique_ptr<Agent> agent;
};
// Throws hdrl::Error naming the file and the problem: not a checkpoint, not an agent file, a
// header that lacks a field, state of another shape.
LoadedAgent load_agent_file(const std::filesystem::path& path);

}  // namespace hdrl::python

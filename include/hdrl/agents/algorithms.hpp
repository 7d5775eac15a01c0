#pragma once

// The algorithms --algo accepts, declared once: each one's name, family, preset (its
// hyperparameters over the Config defaults) and the factory of the agent that runs it. The
// family picks the task defaults that apply to it (task_defaults.hpp). A new algorithm is one
// more entry here, plus its agent's own files.

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "hdrl/agent.hpp"
#include "hdrl/config.hpp"

namespace hdrl {

enum class AlgorithmFamily {
  hdc,  // the HDC agent (docs/method.md §2-§5)
  dqn,  // the DQN baselines (docs/method.md §6); only a build with LibTorch can run them
};

// Builds the agent from a complete config; throws hdrl::Error for an invalid one.
using AgentFactory = std::unique_ptr<Agent> (*)(const Config& config, int observation_size,
                                                int action_count, std::uint64_t seed);

struct Algorithm {
  std::string_view name;
  AlgorithmFamily family;
  Config (*preset)();
  AgentFactory make;
};

// Every algorithm, HDC first, in the order help texts and errors list them.
const std::vector<Algorithm>& algorithms();
// Throws hdrl::Error for an unknown name, listing the known ones.
const Algorithm& find_algorithm(std::string_view name);

// The names of one family's algorithms, and of all of them.
const std::vector<std::string_view>& hdc_algorithms();
const std::vector<std::string_view>& dqn_algorithms();
const std::vector<std::string_view>& all_algorithms();
// The named algorithm's preset; throws hdrl::Error for an unknown name.
Config preset_for(std::string_view algorithm);
// The agent named by --algo, built from a complete config. Throws hdrl::Error for an unknown
// algorithm or an invalid config.
std::unique_ptr<Agent> make_agent(std::string_view algorithm, const Config& config,
                                  int observation_size, int action_count, std::uint64_t seed);

}  // namespace hdrl

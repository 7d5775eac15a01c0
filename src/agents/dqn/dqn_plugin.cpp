// The entry point of the DQN plugin, the shared module that `hdrl` loads when asked for a DQN
// agent: LibTorch's libraries take about a second to load and initialise, which every other
// command and test process then never pays.

#include "hdrl/agents/dqn/dqn_agent.hpp"

extern "C" hdrl::Agent* hdrl_make_dqn_agent(const hdrl::Config& config, int observation_size,
                                            int action_count, std::uint64_t seed) {
  return new hdrl::DqnAgent(config, observation_size, action_count, seed);
}

#include "hdrl/agents/make_agent.hpp"

#include <algorithm>

#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/agents/hdc_agent.hpp"

namespace hdrl {

std::unique_ptr<Agent> make_agent(std::string_view algorithm, const Config& config,
                                  int observation_size, int action_count, std::uint64_t seed) {
  preset_for(algorithm);  // rejects an unknown name with the list of known ones
  if (std::ranges::find(dqn_algorithms(), algorithm) != dqn_algorithms().end()) {
    return make_dqn_agent(config, observation_size, action_count, seed);
  }
  return std::make_unique<HdcAgent>(config, observation_size, action_count, seed);
}

}  // namespace hdrl

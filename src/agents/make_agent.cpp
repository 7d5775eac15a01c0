#include "hdrl/agents/make_agent.hpp"

#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/algorithms.hpp"

namespace hdrl {

std::unique_ptr<Agent> make_agent(std::string_view algorithm, const Config& config,
                                  int observation_size, int action_count, std::uint64_t seed) {
  switch (find_algorithm(algorithm).family) {
    case AlgorithmFamily::hdc:
      return std::make_unique<HdcAgent>(config, observation_size, action_count, seed);
    case AlgorithmFamily::dqn:
      return make_dqn_agent(config, observation_size, action_count, seed);
  }
  return nullptr;  // unreachable: every family is a case above
}

}  // namespace hdrl

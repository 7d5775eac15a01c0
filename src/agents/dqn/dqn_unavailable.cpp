// The DQN factory of a build without LibTorch (HDRL_WITH_TORCH=OFF): it names the missing
// option instead of failing at link time or pretending the algorithm is unknown.

#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/error.hpp"

namespace hdrl {

bool dqn_agents_built() { return false; }

std::unique_ptr<Agent> make_dqn_agent(const Config& /*config*/, int /*observation_size*/,
                                      int /*action_count*/, std::uint64_t /*seed*/) {
  throw Error(
      "this build of hdrl has no DQN agents (configured with HDRL_WITH_TORCH=OFF); install "
      "libtorch-dev and reconfigure with -DHDRL_WITH_TORCH=ON to run ddqn, tdqn or bdqn");
}

}  // namespace hdrl

#include "hdrl/run/make_policy.hpp"

#include <fmt/format.h>

#include "hdrl/agents/lunar_lander_heuristic.hpp"
#include "hdrl/agents/random_policy.hpp"
#include "hdrl/envs/lunar_lander.hpp"
#include "hdrl/error.hpp"

namespace hdrl {

std::vector<std::string> policy_names() { return {"heuristic", "random"}; }

std::unique_ptr<Agent> make_policy(std::string_view policy, std::string_view env_name,
                                   int action_count, std::uint64_t seed) {
  if (policy == "random") return std::make_unique<RandomPolicy>(action_count, seed);
  if (policy == "heuristic") {
    if (!is_lunar_lander(env_name)) {
      throw Error(fmt::format(
          "policy 'heuristic' is Gymnasium's LunarLander controller; {} has no heuristic (use "
          "--policy random, or a LunarLander environment)",
          env_name));
    }
    return std::make_unique<LunarLanderHeuristic>();
  }
  throw Error(
      fmt::format("unknown policy '{}' (policies: {})", policy, fmt::join(policy_names(), ", ")));
}

}  // namespace hdrl

#pragma once

// What greedy evaluation must be for a learning agent: invisible to training, and for an
// ensemble the members' majority vote. Both agent families are checked with these.

#include <cmath>
#include <vector>

#include "hdrl/agents/off_policy_agent.hpp"

namespace hdrl::testing {

// A stream of four-entry observations that never repeats within a run.
inline std::vector<float> scripted_observation(int t) {
  const auto x = static_cast<float>(t);
  return {0.1F * std::sin(x), 0.1F * std::cos(0.7F * x), 0.05F * std::sin(1.3F * x), 0.02F};
}

// The actions an agent takes over `steps` steps of 20-step episodes that reward action 1, and
// the updates it made; with evaluate_between, a greedy action is asked for before every act.
struct TrainingTrace {
  std::vector<int> actions;
  long long updates = 0;
  bool operator==(const TrainingTrace&) const = default;
};

inline TrainingTrace train_on_script(OffPolicyAgent& agent, int steps, bool evaluate_between) {
  TrainingTrace trace;
  agent.on_episode_start();
  for (int t = 0; t < steps; ++t) {
    const std::vector<float> observation = scripted_observation(t);
    if (evaluate_between) agent.greedy_act(scripted_observation(t + 1000));
    const int action = agent.act(observation);
    trace.actions.push_back(action);
    const bool episode_ends = t % 20 == 19;
    agent.observe({observation, action, action == 1 ? 1.0 : 0.0, scripted_observation(t + 1),
                   episode_ends, false});
    if (episode_ends) {
      agent.on_episode_end();
      agent.on_episode_start();
    }
  }
  trace.updates = agent.updates();
  return trace;
}

// The action most members choose greedily, ties to the lowest: what greedy_act must return.
inline int majority_of_members(OffPolicyAgent& agent, int members, int actions,
                               const std::vector<float>& observation) {
  std::vector<int> votes(static_cast<std::size_t>(actions), 0);
  for (int member = 0; member < members; ++member) {
    ++votes[static_cast<std::size_t>(agent.member_greedy_action(member, observation))];
  }
  int best = 0;
  for (int a = 1; a < actions; ++a) {
    if (votes[static_cast<std::size_t>(a)] > votes[static_cast<std::size_t>(best)]) best = a;
  }
  return best;
}

}  // namespace hdrl::testing

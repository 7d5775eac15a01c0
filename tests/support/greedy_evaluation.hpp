#pragma once

// What greedy evaluation must be for a learning agent: invisible to training, and for an
// ensemble the members' majority vote. Both agent families are checked with these.

#include <cmath>
#include <set>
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

// greedy_act against the members' majority (ties to the lowest action) over 40 observations
// spread wide: how often they differed, and how many actions the vote chose.
struct VoteCheck {
  int mismatches = 0;
  std::size_t actions_chosen = 0;
};

inline VoteCheck check_majority_vote(OffPolicyAgent& agent, int members, int actions) {
  VoteCheck check;
  std::set<int> chosen;
  for (int t = 0; t < 40; ++t) {
    const std::vector<float> observation{0.3F * static_cast<float>(t - 20), 1.0F, -0.5F, 0.2F};
    std::vector<int> votes(static_cast<std::size_t>(actions), 0);
    for (int member = 0; member < members; ++member) {
      ++votes[static_cast<std::size_t>(agent.member_greedy_action(member, observation))];
    }
    int majority = 0;
    for (int a = 1; a < actions; ++a) {
      if (votes[static_cast<std::size_t>(a)] > votes[static_cast<std::size_t>(majority)]) {
        majority = a;
      }
    }
    const int action = agent.greedy_act(observation);
    check.mismatches += action == majority ? 0 : 1;
    chosen.insert(action);
  }
  check.actions_chosen = chosen.size();
  return check;
}

}  // namespace hdrl::testing

#pragma once

// Which ensemble members an agent acts with: a per-step resampling agent (TQHD, TDQN) should
// change its member within an episode, a per-episode one (BQHD, BDQN) only between episodes.
// Templates, because HdcAgent and DqnAgent both have acting_member() and the Agent interface
// does not.

#include <set>
#include <vector>

namespace hdrl::testing {

// The members that act over `steps` steps of one episode.
template <class EnsembleAgent>
std::set<int> members_acting_within_an_episode(EnsembleAgent& agent,
                                               const std::vector<float>& observation, int steps) {
  agent.on_episode_start();
  std::set<int> members;
  for (int t = 0; t < steps; ++t) {
    agent.act(observation);
    members.insert(agent.acting_member());
  }
  return members;
}

struct MembersAcrossEpisodes {
  std::set<int> members;            // the member each episode started with
  int changes_within_episodes = 0;  // steps that acted with another member than their episode's
};

template <class EnsembleAgent>
MembersAcrossEpisodes members_acting_across_episodes(EnsembleAgent& agent,
                                                     const std::vector<float>& observation,
                                                     int episodes, int steps_per_episode) {
  MembersAcrossEpisodes result;
  for (int episode = 0; episode < episodes; ++episode) {
    agent.on_episode_start();
    const int member = agent.acting_member();
    for (int t = 0; t < steps_per_episode; ++t) {
      agent.act(observation);
      if (agent.acting_member() != member) ++result.changes_within_episodes;
    }
    agent.on_episode_end();
    result.members.insert(member);
  }
  return result;
}

}  // namespace hdrl::testing

#pragma once

// A trained agent as a fixed policy: its greedy action, by the ensemble's majority vote or by one
// sub-model alone, and nothing learnt. What `hdrl eval --checkpoint` and `hdrl act` run.

#include <memory>
#include <optional>
#include <span>

#include "hdrl/agent.hpp"
#include "hdrl/agents/off_policy_agent.hpp"

namespace hdrl {

class GreedyPolicy final : public Agent {
 public:
  // member: one sub-model's greedy action instead of the vote. Throws hdrl::Error for a member
  // outside the ensemble, or for an agent that has no sub-models to choose from.
  GreedyPolicy(std::unique_ptr<Agent> trained, std::optional<int> member);

  void on_episode_start() override {}
  int act(std::span<const float> observation) override;
  int greedy_act(std::span<const float> observation) override { return act(observation); }
  void observe(const Transition& /*transition*/) override {}
  void on_episode_end() override {}
  void save(ByteWriter& out) const override { trained_->save(out); }
  void load(ByteReader& in) override { trained_->load(in); }

 private:
  std::unique_ptr<Agent> trained_;
  OffPolicyAgent* member_owner_ = nullptr;  // set when one member acts
  int member_ = 0;
};

}  // namespace hdrl

#include "hdrl/run/greedy_policy.hpp"

#include <fmt/format.h>

#include "hdrl/agents/agent_support.hpp"
#include "hdrl/error.hpp"

namespace hdrl {

GreedyPolicy::GreedyPolicy(std::unique_ptr<Agent> trained, std::optional<int> member)
    : trained_(std::move(trained)) {
  if (!member) return;
  member_owner_ = dynamic_cast<OffPolicyAgent*>(trained_.get());
  if (member_owner_ == nullptr) throw Error("this agent has no sub-models to choose one from");
  require_member(*member, member_owner_->ensemble_size());
  member_ = *member;
}

int GreedyPolicy::act(std::span<const float> observation) {
  if (member_owner_ == nullptr) return trained_->greedy_act(observation);
  require_observation(observation, member_owner_->observation_size());
  return member_owner_->member_greedy_action(member_, observation);
}

}  // namespace hdrl

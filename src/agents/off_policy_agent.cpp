#include "hdrl/agents/off_policy_agent.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hdrl/agents/agent_support.hpp"
#include "hdrl/error.hpp"

namespace hdrl {

OffPolicyAgent::OffPolicyAgent(const Config& config, int observation_size, int action_count,
                               std::uint64_t seed, MaskDraw mask_draw, TieBreak acting_ties)
    : common_(validated(config)),
      observation_size_(observation_size),
      action_count_(action_count),
      acting_rng_(Pcg64::for_stream(seed, kActingStream)),
      replay_rng_(Pcg64::for_stream(seed, kReplayStream)),
      replay_(config.replay_capacity, observation_size, config.ensemble_size, config.mask_prob,
              mask_draw),
      schedule_(common_),
      acting_ties_(acting_ties),
      q_values_(static_cast<std::size_t>(std::max(action_count, 0))),
      greedy_votes_(q_values_.size()) {
  if (action_count <= 0) throw Error(fmt::format("agent needs actions, got {}", action_count));
}

void OffPolicyAgent::on_episode_start() {
  schedule_.start_episode(acting_rng_);
  replay_.start_episode();
}

int OffPolicyAgent::act(std::span<const float> observation) {
  require_observation(observation, observation_size_);
  schedule_.start_step(acting_rng_);
  if (acting_rng_.uniform() < schedule_.epsilon()) {
    return static_cast<int>(acting_rng_.integers(0, action_count_));
  }
  const int member = schedule_.state().acting_member;
  if (acting_ties_ == TieBreak::lowest_action) return member_greedy_action(member, observation);
  member_q_values(member, observation, q_values_);
  const float best = *std::max_element(q_values_.begin(), q_values_.end());
  int ties = 0;
  int choice = 0;
  for (int a = 0; a < action_count_; ++a) {
    if (q_values_[static_cast<std::size_t>(a)] == best && acting_rng_.integers(0, ++ties) == 0) {
      choice = a;
    }
  }
  return choice;
}

int OffPolicyAgent::member_greedy_action(int member, std::span<const float> observation) {
  member_q_values(member, observation, q_values_);
  return static_cast<int>(std::max_element(q_values_.begin(), q_values_.end()) - q_values_.begin());
}

int OffPolicyAgent::greedy_act(std::span<const float> observation) {
  require_observation(observation, observation_size_);
  std::fill(greedy_votes_.begin(), greedy_votes_.end(), 0);
  for (int member = 0; member < common_.ensemble_size; ++member) {
    ++greedy_votes_[static_cast<std::size_t>(member_greedy_action(member, observation))];
  }
  return static_cast<int>(std::max_element(greedy_votes_.begin(), greedy_votes_.end()) -
                          greedy_votes_.begin());
}

void OffPolicyAgent::observe(const Transition& transition) {
  require_finite(transition.next_observation, "next observation");
  if (!std::isfinite(transition.reward)) {
    throw Error(fmt::format("reward is {} (rewards must be finite)", transition.reward));
  }
  const int slot = replay_.add(transition.observation, transition.action, transition.reward,
                               transition.next_observation, transition.terminated, replay_rng_);
  on_stored(slot, transition);
  const StepDue due = schedule_.count_step(replay_.size());
  if (due.train) {
    for (int step = 0; step < common_.gradient_steps; ++step) {
      learn();
      schedule_.count_update();
    }
  }
  if (due.sync_target) sync_target();
}

void OffPolicyAgent::on_episode_end() {
  if (schedule_.count_episode()) sync_target();
}

void OffPolicyAgent::save(ByteWriter& out) const {
  const ScheduleState& state = schedule_.state();
  out.put(observation_size_);
  out.put(action_count_);
  out.put(state.steps);
  out.put(state.episodes);
  out.put(state.updates);
  out.put(state.acting_member);
  acting_rng_.save(out);
  replay_rng_.save(out);
  replay_.save(out);
  save_model(out);
}

void OffPolicyAgent::load(ByteReader& in) {
  in.expect(observation_size_, "agent observation size");
  in.expect(action_count_, "agent action count");
  ScheduleState state;
  state.steps = in.get<long long>("schedule steps");
  state.episodes = in.get<long long>("schedule episodes");
  state.updates = in.get<long long>("schedule updates");
  state.acting_member = in.get<int>("acting member");
  try {
    schedule_.restore(state);
  } catch (const Error& error) {
    in.fail(error.what());
  }
  acting_rng_ = Pcg64::load(in);
  replay_rng_ = Pcg64::load(in);
  replay_.load(in);
  load_model(in);
}

}  // namespace hdrl

#pragma once

// The step of every learning agent, whatever its Q-function: check what it is given, act
// epsilon-greedily with the acting member, store the transition with its bootstrap mask, and
// train and copy the target when the StepSchedule says so. An agent supplies what differs: its
// greedy action, its training update and its target copy.

#include <cstdint>
#include <span>

#include "hdrl/agent.hpp"
#include "hdrl/agents/step_schedule.hpp"
#include "hdrl/config.hpp"
#include "hdrl/replay/replay_buffer.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

class OffPolicyAgent : public Agent {
 public:
  void on_episode_start() final;
  int act(std::span<const float> observation) final;
  void observe(const Transition& transition) final;
  void on_episode_end() final;

  double epsilon() const { return schedule_.epsilon(); }
  int acting_member() const { return schedule_.state().acting_member; }
  long long steps() const { return schedule_.state().steps; }
  long long updates() const { return schedule_.state().updates; }
  const ScheduleState& schedule_state() const { return schedule_.state(); }
  const ReplayBuffer& replay() const { return replay_; }

 protected:
  // Throws hdrl::Error for an invalid config or no actions.
  OffPolicyAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed,
                 MaskDraw mask_draw);

  const CommonConfig& common() const { return common_; }
  int observation_size() const { return observation_size_; }
  int action_count() const { return action_count_; }
  // The acting generator, for a greedy action that breaks ties at random.
  Pcg64& acting_rng() { return acting_rng_; }
  // batch_size transitions drawn from the replay buffer.
  void sample_minibatch(Minibatch& minibatch) {
    replay_.sample(common_.batch_size, replay_rng_, minibatch);
  }

 private:
  virtual int greedy_action(int member, std::span<const float> observation) = 0;
  // The transition has just been stored in the buffer's `slot`.
  virtual void on_stored(int /*slot*/, const Transition& /*transition*/) {}
  virtual void learn() = 0;
  virtual void sync_target() = 0;

  CommonConfig common_;
  int observation_size_;
  int action_count_;
  Pcg64 acting_rng_;  // acting member, epsilon, random actions, ties
  Pcg64 replay_rng_;  // masks and minibatch sampling
  ReplayBuffer replay_;
  StepSchedule schedule_;
};

}  // namespace hdrl

#pragma once

// The step of every learning agent, whatever its Q-function: check what it is given, act
// epsilon-greedily with the acting member, store the transition with its bootstrap mask, and
// train and copy the target when the StepSchedule says so. An agent supplies what differs: its
// greedy action, its training update and its target copy.

#include <cstdint>
#include <span>
#include <vector>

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
  // Each sub-model's greedy action, and the action most of them choose (ties: the lowest): the
  // ensemble's majority vote, for k = 1 the model's greedy action.
  int greedy_act(std::span<const float> observation) final;
  // Sub-model `member`'s greedy action, ties to the lowest action; moves no generator.
  int member_greedy_action(int member, std::span<const float> observation);
  void observe(const Transition& transition) final;
  void on_episode_end() final;
  // The schedule, both generators and the replay buffer, then the agent's own model.
  void save(ByteWriter& out) const final;
  void load(ByteReader& in) final;

  int ensemble_size() const { return common_.ensemble_size; }
  int observation_size() const { return observation_size_; }
  double epsilon() const { return schedule_.epsilon(); }
  // The training update's step size now (learning_rate, decayed as the schedule says).
  double learning_rate() const { return schedule_.learning_rate(); }
  int acting_member() const { return schedule_.state().acting_member; }
  long long steps() const { return schedule_.state().steps; }
  long long updates() const { return schedule_.state().updates; }
  const ScheduleState& schedule_state() const { return schedule_.state(); }
  const ReplayBuffer& replay() const { return replay_; }

 protected:
  // How acting breaks a tie between greedy actions: at random (from the acting generator) lets a
  // zero model (QHD at the start, or on a sparse task) try every action instead of the first.
  enum class TieBreak { lowest_action, at_random };

  // Throws hdrl::Error for an invalid config or no actions.
  OffPolicyAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed,
                 MaskDraw mask_draw, TieBreak acting_ties);

  const CommonConfig& common() const { return common_; }
  int action_count() const { return action_count_; }
  // batch_size transitions drawn from the replay buffer.
  void sample_minibatch(Minibatch& minibatch) {
    replay_.sample(common_.batch_size,
                   {.steps = common_.n_step, .gamma = static_cast<float>(common_.gamma)},
                   replay_rng_, minibatch);
  }

 private:
  // Sub-model `member`'s Q-values at `observation`, its prior included: one per action, into q.
  virtual void member_q_values(int member, std::span<const float> observation,
                               std::span<float> q) = 0;
  // The transition has just been stored in the buffer's `slot`.
  virtual void on_stored(int /*slot*/, const Transition& /*transition*/) {}
  virtual void learn() = 0;
  virtual void sync_target() = 0;
  // The Q-function's state: what save() and load() add for the agent's own part.
  virtual void save_model(ByteWriter& out) const = 0;
  virtual void load_model(ByteReader& in) = 0;

  CommonConfig common_;
  int observation_size_;
  int action_count_;
  Pcg64 acting_rng_;  // acting member, epsilon, random actions, ties
  Pcg64 replay_rng_;  // masks and minibatch sampling
  ReplayBuffer replay_;
  StepSchedule schedule_;
  TieBreak acting_ties_;
  // Scratch, kept across steps so that acting allocates nothing.
  std::vector<float> q_values_;    // one per action
  std::vector<int> greedy_votes_;  // one per action: greedy_act's count
};

}  // namespace hdrl

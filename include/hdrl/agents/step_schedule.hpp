#pragma once

// When a learning agent re-draws its acting member, trains and copies its target, as SB3's
// OffPolicyAlgorithm decides it for every agent: one schedule for the HDC agent and the DQNs,
// its whole state in one place.

#include <optional>

#include "hdrl/config.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

// Everything the schedule has counted: what a checkpoint saves to resume it.
struct ScheduleState {
  long long steps = 0;     // transitions stored
  long long episodes = 0;  // episodes ended
  long long updates = 0;   // training updates made (gradient_steps each time one is due)
  int acting_member = 0;   // the sub-model (network) that acts

  bool operator==(const ScheduleState&) const = default;
};

// What is due once a transition is stored.
struct StepDue {
  bool train = false;        // every train_every steps after the warm-up, with a full minibatch
  bool sync_target = false;  // every target_sync steps (target_sync_unit = steps)
};

// The step on which count_step first says train, the buffer holding every step so far: the first
// multiple of train_every that holds a minibatch and lies past a warm-up of learning_starts steps.
// None when the warm-up counts episodes, whose lengths decide it.
std::optional<long long> first_update_step(const CommonConfig& config);

class StepSchedule {
 public:
  explicit StepSchedule(const CommonConfig& config) : config_(config) {}

  // Re-draw the acting member from acting_rng when resample is episode (start_episode) or step
  // (start_step, before every action).
  void start_episode(Pcg64& acting_rng);
  void start_step(Pcg64& acting_rng);
  // epsilon_start to epsilon_min, linearly over the first epsilon_decay steps.
  double epsilon() const;
  // learning_rate to learning_rate x learning_rate_final_ratio, linearly over the first
  // learning_rate_decay steps; exactly learning_rate throughout when the ratio is 1.
  double learning_rate() const;
  // Counts a stored transition, the buffer now holding replay_size of them.
  StepDue count_step(int replay_size);
  void count_update() { ++state_.updates; }
  // Counts an ended episode; true when the target is due (target_sync_unit = episodes).
  bool count_episode();

  const ScheduleState& state() const { return state_; }
  // Continues from a saved state; throws hdrl::Error for one this schedule could not reach.
  void restore(const ScheduleState& state);

 private:
  void draw_acting_member(Pcg64& acting_rng);

  CommonConfig config_;
  ScheduleState state_;
};

}  // namespace hdrl

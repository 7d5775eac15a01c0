#include "hdrl/agents/step_schedule.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hdrl/error.hpp"

namespace hdrl {

void StepSchedule::draw_acting_member(Pcg64& acting_rng) {
  state_.acting_member = static_cast<int>(acting_rng.integers(0, config_.ensemble_size));
}

void StepSchedule::start_episode(Pcg64& acting_rng) {
  if (config_.resample == Resample::episode) draw_acting_member(acting_rng);
}

void StepSchedule::start_step(Pcg64& acting_rng) {
  if (config_.resample == Resample::step) draw_acting_member(acting_rng);
}

double StepSchedule::epsilon() const {
  if (state_.steps >= config_.epsilon_decay) return config_.epsilon_min;
  const double progress =
      static_cast<double>(state_.steps) / static_cast<double>(config_.epsilon_decay);
  return config_.epsilon_start + progress * (config_.epsilon_min - config_.epsilon_start);
}

double StepSchedule::learning_rate() const {
  const double progress =
      state_.steps >= config_.learning_rate_decay
          ? 1.0
          : static_cast<double>(state_.steps) / static_cast<double>(config_.learning_rate_decay);
  return config_.learning_rate * (1.0 + progress * (config_.learning_rate_final_ratio - 1.0));
}

std::optional<long long> first_update_step(const CommonConfig& config) {
  const bool counts_episodes = config.learning_starts_unit == CountUnit::episodes;
  if (counts_episodes && config.learning_starts > 0) return std::nullopt;
  const long long past_warm_up = counts_episodes ? 1 : config.learning_starts + 1LL;
  const long long earliest = std::max<long long>(config.batch_size, past_warm_up);
  return (earliest + config.train_every - 1) / config.train_every * config.train_every;
}

StepDue StepSchedule::count_step(int replay_size) {
  ++state_.steps;
  const bool warmed_up = config_.learning_starts_unit == CountUnit::steps
                             ? state_.steps > config_.learning_starts
                             : state_.episodes >= config_.learning_starts;
  return {
      .train =
          replay_size >= config_.batch_size && warmed_up && state_.steps % config_.train_every == 0,
      .sync_target =
          config_.target_sync_unit == CountUnit::steps && state_.steps % config_.target_sync == 0,
  };
}

bool StepSchedule::count_episode() {
  ++state_.episodes;
  return config_.target_sync_unit == CountUnit::episodes &&
         state_.episodes % config_.target_sync == 0;
}

void StepSchedule::restore(const ScheduleState& state) {
  if (state.steps < 0 || state.episodes < 0 || state.updates < 0 || state.acting_member < 0 ||
      state.acting_member >= config_.ensemble_size) {
    throw Error(fmt::format(
        "schedule state (steps {}, episodes {}, updates {}, acting member {} of {}) is impossible",
        state.steps, state.episodes, state.updates, state.acting_member, config_.ensemble_size));
  }
  state_ = state;
}

}  // namespace hdrl

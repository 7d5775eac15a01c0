#include "hdrl/run/training_speed.hpp"

#include <fmt/format.h>

#include <optional>

#include "hdrl/error.hpp"
#include "hdrl/run/train_loop.hpp"

namespace hdrl {

TrainingSpeed time_training(Env& env, Agent& agent, long long warmup_steps, long long timed_steps,
                            std::uint64_t seed) {
  if (warmup_steps < 0) {
    throw Error(fmt::format("the warm-up must not be negative, got {} steps", warmup_steps));
  }
  if (timed_steps <= 0) {
    throw Error(fmt::format("the timed steps must be positive, got {}", timed_steps));
  }
  // One run, so that the timed steps go on from where the warm-up left the episode; the hook
  // marks the clock when the warm-up's last step has been trained on.
  std::optional<double> warmed_up_at = warmup_steps == 0 ? std::optional(0.0) : std::nullopt;
  const StepHook end_of_warmup{.every = warmup_steps, .call = [&](const RunTotals& so_far) {
                                 if (!warmed_up_at) warmed_up_at = so_far.wall_seconds;
                               }};
  const RunTotals totals =
      run_training(env, agent, {.steps = warmup_steps + timed_steps}, seed, nullptr, end_of_warmup);
  return {.timed_steps = totals.total_steps - warmup_steps,
          .seconds = totals.wall_seconds - *warmed_up_at};
}

}  // namespace hdrl

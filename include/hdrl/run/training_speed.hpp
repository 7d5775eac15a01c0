#pragma once

// How fast training runs on this machine: the environment steps per second of the loop that
// `hdrl train` runs (run_training), without its files, timed only once a warm-up has filled the
// replay buffer far enough that every step pays for its update. What `hdrl bench` reports.

#include <cstdint>

#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"

namespace hdrl {

struct TrainingSpeed {
  long long timed_steps = 0;
  double seconds = 0.0;  // wall time of the timed steps alone

  double steps_per_second() const { return static_cast<double>(timed_steps) / seconds; }
};

// Trains for warmup_steps + timed_steps environment steps from env.reset(seed), episodes
// running on across both, and times the last timed_steps. Throws hdrl::Error for a negative
// warm-up or a timed_steps that is not positive.
TrainingSpeed time_training(Env& env, Agent& agent, long long warmup_steps, long long timed_steps,
                            std::uint64_t seed);

}  // namespace hdrl

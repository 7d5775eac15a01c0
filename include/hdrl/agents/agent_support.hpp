#pragma once

// What every learning agent does the same way, whatever its Q-function: its generator streams
// and the checks on what it is given.

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <span>

#include "hdrl/config.hpp"
#include "hdrl/error.hpp"

namespace hdrl {

// Independent generator streams of one agent, derived from the run's seed.
enum AgentStream : std::uint32_t { kInitStream = 1, kActingStream = 2, kReplayStream = 3 };

// For member initialisers: the config, once validate() has accepted it.
inline const Config& validated(const Config& config) {
  validate(config);
  return config;
}

// Throws hdrl::Error naming the first component that is NaN or infinite.
inline void require_finite(std::span<const float> values, const char* what) {
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (!std::isfinite(values[j])) {
      throw Error(
          fmt::format("{} component {} is {} (observations must be finite)", what, j, values[j]));
    }
  }
}

// Throws hdrl::Error for an observation of the wrong size or with a non-finite component.
inline void require_observation(std::span<const float> observation, int expected_size) {
  if (observation.size() != static_cast<std::size_t>(expected_size)) {
    throw Error(fmt::format("agent expects observations of size {}, got {}", expected_size,
                            observation.size()));
  }
  require_finite(observation, "observation");
}

// Throws hdrl::Error for a sub-model index outside an ensemble of `members`.
inline void require_member(int member, int members) {
  if (member < 0 || member >= members) {
    throw Error(fmt::format("sub-model {} is outside the ensemble's 0..{}", member, members - 1));
  }
}

}  // namespace hdrl

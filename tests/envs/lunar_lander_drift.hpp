#pragma once

// A LunarLander episode that only the time limit ends: with almost no gravity and a seed whose
// push is weak (but not so weak that the lander would fall asleep in mid-air), the lander
// drifts on screen, whatever the reading of its reward.

#include <cmath>
#include <cstdint>

#include "hdrl/envs/lunar_lander.hpp"

namespace hdrl::testing {

inline const EnvOptions kAlmostNoGravity{{"gravity", "-0.001"}};

// The first seed whose initial push is between 20 and about 60 N.
inline std::uint64_t seed_with_a_weak_push() {
  std::uint64_t seed = 0;
  for (LunarLander probe;; ++seed) {
    probe.reset(seed);
    const auto& draws = probe.reset_draws();
    if (std::abs(draws.force_x) < 60 && std::abs(draws.force_y) < 60 &&
        std::hypot(draws.force_x, draws.force_y) > 20) {
      return seed;
    }
  }
}

}  // namespace hdrl::testing

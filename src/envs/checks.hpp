#pragma once

// Checks and bookkeeping shared by the environments, so that every environment words its
// errors the same way and seeds its generator the same way.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "hdrl/env.hpp"
#include "hdrl/rng.hpp"

namespace hdrl::envs_detail {

// "{0, 1}", "{0, 1, 2}", or "{0, ..., n-1}" for larger spaces.
std::string describe_actions(const DiscreteSpace& space);

// Throws hdrl::Error("action 5 is outside CartPole-v1's action space {0, 1}").
void check_action(const DiscreteSpace& space, int action, std::string_view env_name);

// Throws hdrl::Error("CartPole-v1's state has 4 values, got 3").
void check_state_size(std::span<const double> state, std::size_t expected,
                      std::string_view env_name);

// The generator a reset draws from: re-seeded when a seed is given (Gymnasium's
// reset(seed=...)), kept otherwise. Gymnasium seeds a never-seeded generator from OS entropy;
// seed 0 is used instead so that every run is reproducible.
Pcg64& reset_generator(std::optional<Pcg64>& generator, std::optional<std::uint64_t> seed);

}  // namespace hdrl::envs_detail

#include "hdrl/agents/random_policy.hpp"

#include <fmt/format.h>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

// Streams 1 to 3 belong to the HDC agents; a distinct one keeps this policy's draws apart.
constexpr std::uint32_t kRandomPolicyStream = 4;

}  // namespace

RandomPolicy::RandomPolicy(int action_count, std::uint64_t seed)
    : action_count_(action_count), rng_(Pcg64::for_stream(seed, kRandomPolicyStream)) {
  if (action_count < 1) {
    throw Error(fmt::format("a random policy needs at least one action, got {}", action_count));
  }
}

int RandomPolicy::act(std::span<const float> /*observation*/) {
  return static_cast<int>(rng_.integers(0, action_count_));
}

}  // namespace hdrl

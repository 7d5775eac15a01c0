#include "hdrl/agents/lunar_lander_heuristic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

constexpr std::size_t kObservationSize = 8;
// Below these the controller leaves the engines off: firing costs fuel and shakes the lander.
constexpr double kHoverThreshold = 0.05;
constexpr double kAngleThreshold = 0.05;

}  // namespace

int lunar_lander_heuristic_action(std::span<const float> observation) {
  if (observation.size() != kObservationSize) {
    throw Error(fmt::format("the LunarLander heuristic reads {} observation values, got {}",
                            kObservationSize, observation.size()));
  }
  // x, y, vx, vy, angle, angular velocity (all scaled as the observation scales them), contacts.
  const double x = observation[0], y = observation[1];
  const double vx = observation[2], vy = observation[3];
  const double angle = observation[4], spin = observation[5];
  const bool leg_down = observation[6] != 0.0F || observation[7] != 0.0F;

  // Lean toward the pad, more so when drifting away from it, but never more than 0.4 rad.
  const double angle_target = std::clamp(x * 0.5 + vx * 1.0, -0.4, 0.4);
  // Hover higher the farther off the pad, so that the lander arrives above it before descending.
  const double hover_target = 0.55 * std::abs(x);
  double angle_todo = (angle_target - angle) * 0.5 - spin * 1.0;
  double hover_todo = (hover_target - y) * 0.5 - vy * 0.5;
  if (leg_down) {
    // On the ground: stop steering and only brake the fall.
    angle_todo = 0.0;
    hover_todo = -vy * 0.5;
  }

  if (hover_todo > std::abs(angle_todo) && hover_todo > kHoverThreshold) return 2;
  if (angle_todo < -kAngleThreshold) return 3;
  if (angle_todo > kAngleThreshold) return 1;
  return 0;
}

}  // namespace hdrl

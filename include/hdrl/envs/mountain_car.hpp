#pragma once

// Gymnasium 1.4's MountainCarEnv (discrete actions), bit for bit.

#include <optional>

#include "hdrl/env.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

struct MountainCarConfig {
  // The episode terminates at position >= 0.5 once the velocity is at least this.
  double goal_velocity = 0.0;
};

class MountainCar final : public Env, public StateRestorable, public Drawable {
 public:
  explicit MountainCar(MountainCarConfig config = {});

  // Draws the position from uniform(-0.6, -0.4) with velocity 0, as Gymnasium does. Without a
  // seed the generator continues; before the first seed it is seeded with 0.
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  // Its info: goal_reached once the car is at the flag, the step that terminates.
  StepResult step(int action) override;

  const BoxSpace& observation_space() const override { return observation_space_; }
  const DiscreteSpace& action_space() const override { return action_space_; }
  std::optional<Pcg64>* generator() override { return &rng_; }

  // [position, velocity]
  std::vector<double> state() const override;
  Observation current_observation() const override;
  StateRestorable* restorable() override { return this; }
  void set_state(std::span<const double> state) override;
  // Gymnasium's picture: the hill, the car on it, tilted with the slope, and the goal's flag.
  const Drawable* drawable() const override { return this; }
  Scene scene() const override;
  double frames_per_second() const override { return 30.0; }

 private:
  MountainCarConfig config_;
  BoxSpace observation_space_;
  DiscreteSpace action_space_{3};
  std::optional<Pcg64> rng_;
  double position_ = 0.0, velocity_ = 0.0;
};

}  // namespace hdrl

#pragma once

// Gymnasium 1.4's CartPoleEnv, bit for bit: float64 state, float32 observation.

#include <optional>

#include "hdrl/env.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

struct CartPoleConfig {
  enum class Integrator { euler, semi_implicit_euler };
  // Gymnasium's sutton_barto_reward: 0 per step and -1 on termination instead of 1 per step.
  bool sutton_barto_reward = false;
  Integrator integrator = Integrator::euler;
};

class CartPole final : public Env, public StateRestorable, public Drawable {
 public:
  explicit CartPole(CartPoleConfig config = {});

  // Draws the state from uniform(-0.05, 0.05) as Gymnasium does. Without a seed the generator
  // continues; before the first seed it is seeded with 0 (Gymnasium would use OS entropy).
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  // Its info is empty: a terminated step is a failure, which the flag already says.
  StepResult step(int action) override;

  const BoxSpace& observation_space() const override { return observation_space_; }
  const DiscreteSpace& action_space() const override { return action_space_; }
  std::optional<Pcg64>* generator() override { return &rng_; }

  std::vector<double> state() const override;
  Observation current_observation() const override;
  StateRestorable* restorable() override { return this; }
  void set_state(std::span<const double> state) override;
  // Gymnasium's picture: the track, the cart, the pole on its axle; 4.8 m of track across.
  const Drawable* drawable() const override { return this; }
  Scene scene() const override;
  double frames_per_second() const override { return 50.0; }

 private:
  CartPoleConfig config_;
  BoxSpace observation_space_;
  DiscreteSpace action_space_{2};
  std::optional<Pcg64> rng_;
  double x_ = 0.0, x_dot_ = 0.0, theta_ = 0.0, theta_dot_ = 0.0;
  // Gymnasium's steps_beyond_terminated != None: the episode has already ended once.
  bool terminated_before_ = false;
};

}  // namespace hdrl

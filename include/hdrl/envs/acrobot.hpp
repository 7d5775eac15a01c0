#pragma once

// Gymnasium 1.4's AcrobotEnv, bit for bit: RK4 on float64, float32 observation of cos/sin.

#include <array>
#include <optional>

#include "hdrl/env.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

struct AcrobotConfig {
  // Gymnasium's book_or_nips: "book" (Sutton and Barto's equation) or "nips" (the paper's,
  // without the dtheta1^2 term).
  enum class Dynamics { book, nips };
  Dynamics dynamics = Dynamics::book;
};

class Acrobot final : public Env, public StateRestorable, public Drawable {
 public:
  explicit Acrobot(AcrobotConfig config = {});

  // Draws the state from uniform(-0.1, 0.1) rounded to float32, as Gymnasium does. Without a
  // seed the generator continues; before the first seed it is seeded with 0.
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  // Its info: goal_reached once the tip swings above the line, the step that terminates.
  StepResult step(int action) override;

  const BoxSpace& observation_space() const override { return observation_space_; }
  const DiscreteSpace& action_space() const override { return action_space_; }
  std::optional<Pcg64>* generator() override { return &rng_; }

  // [theta1, theta2, dtheta1, dtheta2]
  std::vector<double> state() const override;
  Observation current_observation() const override;
  StateRestorable* restorable() override { return this; }
  void set_state(std::span<const double> state) override;
  // Gymnasium's picture: the two links hanging from the pivot, and the line the tip must cross.
  const Drawable* drawable() const override { return this; }
  Scene scene() const override;
  double frames_per_second() const override { return 15.0; }

 private:
  AcrobotConfig config_;
  BoxSpace observation_space_;
  DiscreteSpace action_space_{3};
  std::optional<Pcg64> rng_;
  std::array<double, 4> state_{};
};

}  // namespace hdrl

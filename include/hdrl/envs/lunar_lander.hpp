#pragma once

// Gymnasium 1.4's LunarLander-v3 (discrete actions) on Box2D 2.4. The generator's draws (terrain,
// initial push, wind phases, engine dispersion) follow Gymnasium's order exactly, so a seed gives
// Gymnasium's terrain and push; the dynamics are Box2D 2.4's, whose joint solver differs from the
// 2.3 engine Gymnasium ships, so trajectories are not bit-identical to Gymnasium's.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "hdrl/env.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

// The registered variants: "LunarLander-v3" and the paper's sparse task read four ways,
// "LunarLander-sparse", "LunarLander-sparse-crash", "LunarLander-delayed" and
// "LunarLander-touchdown".
inline bool is_lunar_lander(std::string_view env_name) {
  return env_name.starts_with("LunarLander-");
}

// The reward of the step on which the lander comes to rest, in every variant.
inline constexpr double kLunarLanderAtRestReward = 100.0;

struct LunarLanderConfig {
  enum class Reward {
    shaped,  // Gymnasium's: shaping differences, fuel costs, -100 on a crash, +100 at rest
    sparse,  // the paper's harder task: +100 at rest, 0 on every other step, crash included
    // Only Gymnasium's terminal outcomes: +100 at rest, -100 on a crash or leaving the screen,
    // 0 on every other step.
    sparse_crash,
    // The goal read as a touchdown: +100 on the first step with both legs on the ground and the
    // hull clear (or at rest), which ends the episode; 0 on every other step, a crash or leaving
    // the screen ending it too.
    touchdown,
  };
  // LunarLander-delayed is `shaped` with its return held back by DelayedReward (wrappers.hpp),
  // which must see the time limit's truncation and so cannot live in the environment.
  double gravity = -10.0;  // m/s^2; Gymnasium requires -12 < gravity < 0
  bool enable_wind = false;
  double wind_power = 15.0;       // peak wind force, N
  double turbulence_power = 1.5;  // peak torque, N m
  Reward reward = Reward::shaped;
};

// What reset drew from the generator, in Gymnasium's order, for checking against numpy.
struct LunarLanderResetDraws {
  std::array<double, 12> heights{};     // uniform(0, H/2) each, before the helipad flattens 3..7
  std::array<double, 11> terrain_y{};   // the smoothed heights at x = 0, 2, ..., 20 m
  double force_x = 0.0, force_y = 0.0;  // the initial push, N, acting during the hidden step
  std::int64_t wind_index = 0, torque_index = 0;  // drawn only with wind; 0 otherwise
};

class LunarLander final : public Env, public Drawable {
 public:
  // `name` is the registered name that errors mention.
  explicit LunarLander(LunarLanderConfig config = {}, std::string name = "LunarLander-v3");
  ~LunarLander() override;
  LunarLander(const LunarLander&) = delete;
  LunarLander& operator=(const LunarLander&) = delete;

  // Builds a fresh world (as Gymnasium v3 does) and ends with Gymnasium's hidden no-op step,
  // whose observation it returns. Without a seed the generator continues; before the first seed
  // it is seeded with 0.
  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  // 0 no-op, 1 left orientation engine, 2 main engine, 3 right orientation engine. Its info:
  // landed once the lander has come to rest (Box2D put it to sleep), crashed once the hull has
  // hit the ground without coming to rest. Either ends the episode; leaving the screen ends it
  // with neither.
  StepResult step(int action) override;

  const BoxSpace& observation_space() const override { return observation_space_; }
  const DiscreteSpace& action_space() const override { return action_space_; }
  std::optional<Pcg64>* generator() override { return &rng_; }

  // The lander body's origin, orientation and motion, and the legs' ground contacts:
  // [x (m), y (m), angle (rad), vx (m/s), vy (m/s), angular velocity (rad/s), contact of
  // Gymnasium's legs[0] (the leg on the +x side), contact of legs[1] (-x side)], contacts 0 or 1,
  // the same flags as observation values 6 and 7. As in Gymnasium, a leg's flag follows its
  // latest contact event: a leg resting across the vertex between two terrain edges reads 0 once
  // one of its two contacts ends.
  // restorable() stays null: a Box2D world's contacts, joint impulses and sleep timers are not
  // part of any state vector, so an episode can only be reproduced from its seed.
  std::vector<double> state() const override;
  // The observation of the last step (or of reset's hidden step).
  Observation current_observation() const override;

  // Gymnasium's picture: the black sky above the terrain, the helipad's flags, the legs and the
  // hull where Box2D has them; not the engines' exhaust particles, which are decoration.
  const Drawable* drawable() const override { return this; }
  Scene scene() const override;
  double frames_per_second() const override { return 50.0; }

  const LunarLanderResetDraws& reset_draws() const { return draws_; }

 private:
  struct Episode;  // the Box2D world and the flags Gymnasium keeps beside it

  // One Gymnasium step; reset's hidden step is one too.
  StepResult advance(int action);
  void require_episode(const char* operation) const;

  LunarLanderConfig config_;
  std::string name_;
  BoxSpace observation_space_;
  DiscreteSpace action_space_{4};
  std::optional<Pcg64> rng_;
  LunarLanderResetDraws draws_;
  std::unique_ptr<Episode> episode_;
};

}  // namespace hdrl

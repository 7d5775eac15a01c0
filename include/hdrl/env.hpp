#pragma once

// The environment interface: as small as dm_env's or Gymnasium's. Agents never see an Env and
// environments never see an agent; the runner connects the two.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hdrl/rng.hpp"
#include "hdrl/scene.hpp"

namespace hdrl {

using Observation = std::vector<float>;

struct BoxSpace {
  std::vector<float> low;
  std::vector<float> high;
  std::size_t size() const { return low.size(); }
};

struct DiscreteSpace {
  int n = 0;
  bool contains(int action) const { return action >= 0 && action < n; }
};

// What an environment knows about the step beyond its reward and flags. Each environment fills
// the fields it knows and leaves the rest empty, so that a caller can tell "no" from "not known".
struct StepInfo {
  std::optional<bool> goal_reached{};   // the step ended in the task's goal
  std::optional<bool> landed{};         // LunarLander: the lander came to rest on this step
  std::optional<bool> crashed{};        // LunarLander: the hull hit the ground, not at rest
  std::optional<int> furthest_state{};  // Chain: furthest state so far; DeepSea: furthest column
};

struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;  // a terminal state of the task: the value beyond it is zero
  bool truncated = false;   // cut short (time limit): the value beyond it still counts
  StepInfo info{};
};

// The capability to overwrite an environment's state, for replays from a recorded state. Only
// environments whose whole state fits in state() offer it.
class StateRestorable {
 public:
  // Throws hdrl::Error on a wrong length or an impossible value; it does not touch step counters.
  virtual void set_state(std::span<const double> state) = 0;

 protected:
  ~StateRestorable() = default;
};

// The capability to be pictured: what the current state looks like, as shapes (scene.hpp). It
// reads more than state() where the picture needs it (LunarLander's terrain and legs).
class Drawable {
 public:
  // Throws hdrl::Error before the first reset, for an environment that has no state until then.
  virtual Scene scene() const = 0;
  // Steps per second of the environment's own time, as Gymnasium's render_fps: an animation
  // that shows every step at this rate shows the motion at its speed.
  virtual double frames_per_second() const = 0;

 protected:
  ~Drawable() = default;
};

class Env {
 public:
  virtual ~Env() = default;

  // With a seed the environment's generator is re-seeded (Gymnasium's reset(seed=...));
  // without one it continues from where it is.
  virtual Observation reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  // Throws hdrl::Error for an action outside action_space().
  virtual StepResult step(int action) = 0;

  virtual const BoxSpace& observation_space() const = 0;
  virtual const DiscreteSpace& action_space() const = 0;

  // The internal (float64) physical state, for replays against a reference.
  virtual std::vector<double> state() const = 0;
  // The observation of the current internal state (what reset would return after set_state).
  virtual Observation current_observation() const = 0;
  // This environment's StateRestorable side, or nullptr if it cannot restore a state.
  virtual StateRestorable* restorable() { return nullptr; }
  // This environment's Drawable side, or nullptr if it cannot be pictured.
  virtual const Drawable* drawable() const { return nullptr; }
  // The generator that reset() continues, or nullptr for an environment that draws nothing.
  // Between two episodes it is all of an environment's future that its options do not fix: a
  // checkpoint saves it, and a resumed run restores it before its next reset().
  virtual std::optional<Pcg64>* generator() { return nullptr; }
};

// Environment options as given on the command line (--env-opt key=value).
using EnvOptions = std::map<std::string, std::string>;

}  // namespace hdrl

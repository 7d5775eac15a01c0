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

struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;  // a terminal state of the task: the value beyond it is zero
  bool truncated = false;   // cut short (time limit): the value beyond it still counts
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

  // The internal (float64) physical state, for replays against a reference. set_state throws
  // hdrl::Error on a wrong length; it does not touch step counters.
  virtual std::vector<double> state() const = 0;
  virtual void set_state(std::span<const double> state) = 0;
  // The observation of the current internal state (what reset would return after set_state).
  virtual Observation observe() const = 0;
};

// Environment options as given on the command line (--env-opt key=value).
using EnvOptions = std::map<std::string, std::string>;

}  // namespace hdrl

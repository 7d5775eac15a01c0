#pragma once

// Any Python object with Gymnasium's reset/step as an hdrl::Env, so that run_training drives it
// as it drives the library's own environments. Each call takes the GIL, which the training loop
// has released; an exception raised in Python goes through the loop unchanged.

#include <pybind11/pybind11.h>

#include "hdrl/env.hpp"

namespace hdrl::python {

class PythonEnv final : public Env {
 public:
  // Reads observation_space (shape, and low and high when it has them) and action_space.n.
  // Made and destroyed with the GIL held.
  explicit PythonEnv(pybind11::object env);

  Observation reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  StepResult step(int action) override;
  const BoxSpace& observation_space() const override { return observation_space_; }
  const DiscreteSpace& action_space() const override { return action_space_; }
  // Not known to hdrl: throw hdrl::Error (nothing in training asks for them).
  std::vector<double> state() const override;
  Observation current_observation() const override;

 private:
  pybind11::object env_;
  BoxSpace observation_space_;
  DiscreteSpace action_space_;
};

}  // namespace hdrl::python

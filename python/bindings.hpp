#pragma once

// The module's parts, each bound in its own file, and the objects that Python holds.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "agent_file.hpp"
#include "hdrl/agent.hpp"
#include "hdrl/env.hpp"

namespace hdrl::python {

// Gymnasium's Box and Discrete, as far as hdrl's spaces go.
struct Box {
  pybind11::array_t<float> low;
  pybind11::array_t<float> high;
};
struct Discrete {
  int n = 0;
};

// An environment of the registry, with its spaces as Python sees them.
struct EnvHandle {
  std::string name;
  std::unique_ptr<Env> env;
  Box observation_space;
  Discrete action_space;
};

// An agent with what it was made from, which its file records.
struct AgentHandle {
  AgentSpec spec;
  std::unique_ptr<Agent> agent;
};

void bind_envs(pybind11::module_& module);
void bind_agents(pybind11::module_& module);
void bind_training(pybind11::module_& module);

}  // namespace hdrl::python

// The Python module `hdrl`. The library's hdrl::Error becomes hdrl.Error, a ValueError, with the
// library's message: what the command line would print for the same bad input.

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/error.hpp"

PYBIND11_MODULE(hdrl, module) {
  module.doc() =
      "Hyperdimensional reinforcement learning: hdrl's environments, agents and "
      "training loop.";
  module.attr("__version__") = HDRL_VERSION;
  module.attr("has_dqn") = hdrl::dqn_agents_built();
  pybind11::register_exception<hdrl::Error>(module, "Error", PyExc_ValueError);
  hdrl::python::bind_envs(module);
  hdrl::python::bind_agents(module);
  hdrl::python::bind_training(module);
}

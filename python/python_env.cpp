#include "python_env.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <limits>

#include "arrays.hpp"
#include "hdrl/error.hpp"

namespace py = pybind11;

namespace hdrl::python {
namespace {

// What `method` returned, as a tuple of the items that Gymnasium's API names in `form`.
py::tuple as_tuple(const py::object& value, std::size_t size, const char* method,
                   const char* form) {
  if (!py::isinstance<py::tuple>(value) || py::len(value) != size) {
    throw py::type_error(
        fmt::format("the environment's {} must return {}, as Gymnasium's does", method, form));
  }
  return value.cast<py::tuple>();
}

// A space's low or high, or `fill` throughout for a space that has none.
std::vector<float> bound(const py::object& space, const char* name, std::size_t size, float fill) {
  if (!py::hasattr(space, name)) return std::vector<float>(size, fill);
  return observation_from(space.attr(name));
}

}  // namespace

PythonEnv::PythonEnv(py::object env) : env_(std::move(env)) {
  const py::object space = env_.attr("observation_space");
  const auto shape = space.attr("shape").cast<std::vector<std::size_t>>();
  if (shape.size() != 1) {
    throw Error(
        fmt::format("the environment's observations have {} dimensions; hdrl's agents "
                    "take vectors",
                    shape.size()));
  }
  const float infinity = std::numeric_limits<float>::infinity();
  observation_space_ = {.low = bound(space, "low", shape[0], -infinity),
                        .high = bound(space, "high", shape[0], infinity)};
  action_space_ = {.n = env_.attr("action_space").attr("n").cast<int>()};
}

Observation PythonEnv::reset(std::optional<std::uint64_t> seed) {
  py::gil_scoped_acquire gil;
  const py::object result =
      seed ? env_.attr("reset")(py::arg("seed") = *seed) : env_.attr("reset")();
  return observation_from(as_tuple(result, 2, "reset()", "(observation, info)")[0]);
}

StepResult PythonEnv::step(int action) {
  py::gil_scoped_acquire gil;
  const py::tuple result = as_tuple(env_.attr("step")(action), 5, "step()",
                                    "(observation, reward, terminated, truncated, info)");
  StepResult step{.observation = observation_from(result[0]),
                  .reward = py::float_(result[1]).cast<double>(),
                  .terminated = py::bool_(result[2]).cast<bool>(),
                  .truncated = py::bool_(result[3]).cast<bool>()};
  const py::object info = result[4];
  if (py::isinstance<py::dict>(info) && info.contains("furthest_state")) {
    step.info.furthest_state = info["furthest_state"].cast<int>();
  }
  return step;
}

std::vector<double> PythonEnv::state() const {
  throw Error("an environment written in Python has no state that hdrl can read");
}

Observation PythonEnv::current_observation() const {
  throw Error("an environment written in Python has no observation that hdrl can read");
}

}  // namespace hdrl::python

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hdrl/envs/registry.hpp"
#include "text_values.hpp"

namespace py = pybind11;

namespace hdrl::python {
namespace {

py::array_t<float> read_only_copy(const std::vector<float>& values) {
  py::array_t<float> array(static_cast<py::ssize_t>(values.size()), values.data());
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

py::dict info_dict(const StepInfo& info) {
  py::dict dict;
  if (info.goal_reached) dict["goal_reached"] = *info.goal_reached;
  if (info.landed) dict["landed"] = *info.landed;
  if (info.crashed) dict["crashed"] = *info.crashed;
  if (info.furthest_state) dict["furthest_state"] = *info.furthest_state;
  return dict;
}

std::unique_ptr<EnvHandle> make_env_handle(const std::string& name, const py::kwargs& options) {
  EnvOptions texts;
  for (const auto& [key, value] : options) {
    const auto text_key = key.cast<std::string>();
    texts.emplace(text_key, as_text(value, text_key));
  }
  auto handle = std::make_unique<EnvHandle>();
  handle->name = name;
  handle->env = make_env(name, texts);
  const BoxSpace& box = handle->env->observation_space();
  handle->observation_space = {.low = read_only_copy(box.low), .high = read_only_copy(box.high)};
  handle->action_space = {.n = handle->env->action_space().n};
  return handle;
}

}  // namespace

void bind_envs(py::module_& module) {
  py::class_<Box>(module, "Box", "The observation space: float32 vectors between low and high.")
      .def_property_readonly("shape", [](const Box& box) { return py::make_tuple(box.low.size()); })
      .def_property_readonly("dtype", [](const Box&) { return py::dtype::of<float>(); })
      .def_readonly("low", &Box::low)
      .def_readonly("high", &Box::high)
      .def("__repr__",
           [](const Box& box) { return fmt::format("Box(shape=({},))", box.low.size()); });

  py::class_<Discrete>(module, "Discrete", "The action space: the actions 0 to n - 1.")
      .def_readonly("n", &Discrete::n)
      .def_property_readonly("shape", [](const Discrete&) { return py::tuple(); })
      .def("__repr__", [](const Discrete& space) { return fmt::format("Discrete({})", space.n); });

  py::class_<EnvHandle>(module, "Env", "An environment of hdrl's registry, with Gymnasium's API.")
      .def_readonly("name", &EnvHandle::name)
      .def_readonly("observation_space", &EnvHandle::observation_space)
      .def_readonly("action_space", &EnvHandle::action_space)
      .def(
          "reset",
          [](EnvHandle& handle, std::optional<std::uint64_t> seed) {
            return py::make_tuple(to_array(handle.env->reset(seed)), py::dict());
          },
          py::arg("seed") = py::none(),
          "Starts an episode: (observation, info). A seed re-seeds the environment's generator; "
          "without one it continues.")
      .def(
          "step",
          [](EnvHandle& handle, int action) {
            StepResult result = handle.env->step(action);
            return py::make_tuple(to_array(std::move(result.observation)), result.reward,
                                  result.terminated, result.truncated, info_dict(result.info));
          },
          py::arg("action"), "(observation, reward, terminated, truncated, info)")
      .def(
          "close", [](EnvHandle&) {}, "Nothing to release; there for Gymnasium's API.");

  module.def("make_env", &make_env_handle, py::arg("name"),
             "The registered environment `name`; keyword arguments are its options, as "
             "`hdrl train --env-opt key=value` takes them.");
}

}  // namespace hdrl::python

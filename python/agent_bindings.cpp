#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <nlohmann/json.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hdrl/agents/agent_support.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "text_values.hpp"

namespace py = pybind11;

namespace hdrl::python {
namespace {

// A Python dict of the same JSON value; json's own reader keeps every number as it was written.
py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

// The preset, then every keyword in the order given, as `--set` applies them, then validation.
Config config_from(const std::string& algo, const py::kwargs& settings) {
  Config config = preset_for(algo);
  for (const auto& [key, value] : settings) {
    const auto name = key.cast<std::string>();
    set_key(config, name, as_text(value, name));
  }
  validate(config);
  return config;
}

std::unique_ptr<AgentHandle> make_handle(const std::string& algo, int observation_size,
                                         int action_count, std::uint64_t seed,
                                         const py::kwargs& settings) {
  auto handle = std::make_unique<AgentHandle>();
  handle->spec = {.algo = algo,
                  .config = config_from(algo, settings),
                  .observation_size = observation_size,
                  .action_count = action_count,
                  .seed = seed};
  handle->agent = make_agent_from(handle->spec);
  return handle;
}

// What training feeds observe() comes from act() and the environment, so observe() checks no
// more than the next observation and the reward (and replay the sizes): a transition made in
// Python gets act()'s checks on both observations, and its action is checked against the agent's.
void observe(AgentHandle& handle, const FloatArray& observation, int action, double reward,
             const FloatArray& next_observation, bool terminated, bool truncated) {
  const std::span<const float> before = observation_values(observation);
  const std::span<const float> after = observation_values(next_observation);
  require_observation(before, handle.spec.observation_size);
  require_observation(after, handle.spec.observation_size);
  if (action < 0 || action >= handle.spec.action_count) {
    throw Error(fmt::format("action {} is out of range: the agent has actions 0 to {}", action,
                            handle.spec.action_count - 1));
  }
  handle.agent->observe({.observation = before,
                         .action = action,
                         .reward = reward,
                         .next_observation = after,
                         .terminated = terminated,
                         .truncated = truncated});
}

py::dict task_defaults_dict(const std::string& env_name, const std::string& algo) {
  py::dict settings;
  for (const TaskDefault& entry : task_defaults_for(env_name, algo)) {
    const std::string_view assignment = entry.assignment;
    const auto equals = assignment.find('=');
    settings[py::str(std::string(assignment.substr(0, equals)))] =
        std::string(assignment.substr(equals + 1));
  }
  return settings;
}

}  // namespace

void bind_agents(py::module_& module) {
  py::class_<AgentHandle>(module, "Agent",
                          "A learning agent: Agent(algo, observation_size, action_count, seed=0, "
                          "**config). The config is the algorithm's preset with the keywords "
                          "over it (the keys of `hdrl train --set`); task defaults are not "
                          "applied (see task_defaults).")
      .def(py::init(&make_handle), py::arg("algo"), py::arg("observation_size"),
           py::arg("action_count"), py::arg("seed") = 0)
      .def_property_readonly("algo", [](const AgentHandle& handle) { return handle.spec.algo; })
      .def_property_readonly("observation_size",
                             [](const AgentHandle& handle) { return handle.spec.observation_size; })
      .def_property_readonly("action_count",
                             [](const AgentHandle& handle) { return handle.spec.action_count; })
      .def_property_readonly("seed", [](const AgentHandle& handle) { return handle.spec.seed; })
      .def_property_readonly(
          "config",
          [](const AgentHandle& handle) { return to_python(to_json(handle.spec.config)); },
          "Every hyperparameter, as summary.json records them.")
      .def(
          "act",
          [](AgentHandle& handle, const FloatArray& observation) {
            return handle.agent->act(observation_values(observation));
          },
          py::arg("observation"), "The action to take, exploring as training does.")
      .def(
          "greedy_act",
          [](AgentHandle& handle, const FloatArray& observation) {
            return handle.agent->greedy_act(observation_values(observation));
          },
          py::arg("observation"),
          "The learnt policy's action (an ensemble's majority vote); changes nothing in the agent.")
      .def("observe", &observe, py::arg("observation"), py::arg("action"), py::arg("reward"),
           py::arg("next_observation"), py::arg("terminated"), py::arg("truncated"),
           "Stores the transition and trains when the schedule says so.")
      .def(
          "begin_episode", [](AgentHandle& handle) { handle.agent->on_episode_start(); },
          "Before an episode's first act().")
      .def(
          "end_episode", [](AgentHandle& handle) { handle.agent->on_episode_end(); },
          "After an episode's last observe().")
      .def(
          "save",
          [](const AgentHandle& handle, const std::filesystem::path& path) {
            save_agent_file(path, handle.spec, *handle.agent);
          },
          py::arg("path"), "Writes the agent's file (atomically).")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            LoadedAgent loaded = load_agent_file(path);
            return std::make_unique<AgentHandle>(
                AgentHandle{.spec = std::move(loaded.spec), .agent = std::move(loaded.agent)});
          },
          py::arg("path"), "The agent that save() wrote, to act and learn on as it would have.");

  module.def("task_defaults", &task_defaults_dict, py::arg("env"), py::arg("algo"),
             "The settings that `hdrl train` applies for this environment and algorithm over the "
             "preset, as keywords for Agent: Agent(algo, n, k, **task_defaults(env, algo)).");
  module.def(
      "algorithms",
      [] { return std::vector<std::string>(all_algorithms().begin(), all_algorithms().end()); },
      "Every algorithm's name.");
}

}  // namespace hdrl::python

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/train_loop.hpp"
#include "python_env.hpp"

namespace py = pybind11;

namespace hdrl::python {
namespace {

// An episode as a row of episodes.csv.
py::dict record_dict(const EpisodeRecord& record) {
  py::dict row;
  row["episode"] = record.episode;
  row["return"] = record.episode_return;
  row["length"] = record.length;
  row["total_steps"] = record.total_steps;
  row["wall_seconds"] = record.wall_seconds;
  if (record.furthest_state) row["furthest_state"] = *record.furthest_state;
  return row;
}

void require_same_shapes(const Env& env, const AgentSpec& agent) {
  const auto observation_size = static_cast<int>(env.observation_space().size());
  if (observation_size != agent.observation_size || env.action_space().n != agent.action_count) {
    throw Error(fmt::format(
        "the environment has observations of size {} and {} actions; the "
        "agent takes {} and {}",
        observation_size, env.action_space().n, agent.observation_size, agent.action_count));
  }
}

// run_training without the GIL: the library's environments never need it, and a Python
// environment takes it for each call. Each episode's record takes it back, for the list and the
// callback, and for a pending KeyboardInterrupt, which then ends the run after that episode.
py::list train(AgentHandle& agent, py::object env, long long episodes,
               std::optional<std::uint64_t> seed, const py::object& callback) {
  if (episodes <= 0) throw Error(fmt::format("episodes must be positive, got {}", episodes));
  std::unique_ptr<PythonEnv> python_env;
  Env* driven = nullptr;
  if (py::isinstance<EnvHandle>(env)) {
    driven = env.cast<EnvHandle&>().env.get();
  } else {
    python_env = std::make_unique<PythonEnv>(env);
    driven = python_env.get();
  }
  require_same_shapes(*driven, agent.spec);
  py::list records;
  const EpisodeCallback on_episode = [&](const EpisodeRecord& record) {
    py::gil_scoped_acquire gil;
    py::dict row = record_dict(record);
    records.append(row);
    if (!callback.is_none()) callback(row);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  {
    py::gil_scoped_release no_gil;
    run_training(*driven, *agent.agent, {.episodes = episodes}, seed.value_or(agent.spec.seed),
                 on_episode);
  }
  return records;
}

}  // namespace

void bind_training(py::module_& module) {
  module.def("train", &train, py::arg("agent"), py::arg("env"), py::arg("episodes"),
             py::arg("seed") = py::none(), py::arg("callback") = py::none(),
             "Trains `agent` on `env` (an hdrl environment or any object with Gymnasium's "
             "reset and step) for `episodes` episodes, as `hdrl train` does: the first reset "
             "takes `seed` (default: the agent's), later ones continue. Returns one dict per "
             "episode with the columns of episodes.csv; callback(dict) is called after each.");
}

}  // namespace hdrl::python

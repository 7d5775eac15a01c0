#include "hdrl/envs/rollout.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "checks.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/json_line.hpp"

namespace hdrl {
namespace {

using nlohmann::json;

// Python's repr of a float: the shortest decimal that reads back as the same double, with ".0"
// on whole numbers so that the output reads like Gymnasium recordings.
void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "NaN";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? "Infinity" : "-Infinity";
    return;
  }
  char buffer[32];
  const auto result = std::to_chars(std::begin(buffer), std::end(buffer), value);
  const std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  out += text;
  if (text.find_first_of(".e") == std::string_view::npos) out += ".0";
}

template <typename Number>
void append_array(std::string& out, const std::vector<Number>& values) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    // A float32 observation widens exactly to double; printed as double it reads back exactly.
    append_number(out, static_cast<double>(values[i]));
  }
  out += ']';
}

void append_bool(std::string& out, bool value) { out += value ? "true" : "false"; }

std::uint64_t read_seed(const json& episode) {
  const auto seed = episode.find("seed");
  if (seed == episode.end()) throw Error("missing \"seed\"");
  if (!seed->is_number_unsigned()) {
    throw Error(fmt::format("seed {} is not a non-negative integer", seed->dump()));
  }
  return seed->get<std::uint64_t>();
}

std::vector<double> read_initial_state(const json& values, const std::string& env_name,
                                       std::size_t state_size) {
  if (!values.is_array()) throw Error("initial_state is not an array of numbers");
  if (values.size() != state_size) {
    throw Error(fmt::format("initial_state has {} values, {}'s state has {}", values.size(),
                            env_name, state_size));
  }
  std::vector<double> state;
  for (const auto& value : values) {
    if (!value.is_number()) {
      throw Error(fmt::format("initial_state value {} is not a number", value.dump()));
    }
    state.push_back(value.get<double>());
  }
  return state;
}

int read_action(const json& step, const DiscreteSpace& space, const std::string& env_name) {
  if (!step.is_object()) throw Error("is not an object with an \"action\"");
  const auto action = step.find("action");
  if (action == step.end()) throw Error("missing \"action\"");
  if (!action->is_number_integer()) {
    throw Error(fmt::format("action {} is not an integer", action->dump()));
  }
  // nlohmann reads every non-negative integer as unsigned, and a negative one is outside.
  const bool inside = action->is_number_unsigned() &&
                      action->get<std::uint64_t>() < static_cast<std::uint64_t>(space.n);
  if (!inside) {
    throw Error(fmt::format("action {} is outside {}'s action space {}", action->dump(), env_name,
                            envs_detail::describe_actions(space)));
  }
  return action->get<int>();
}

// One episode: reset, optional state overwrite, the actions; the output line without newline.
std::string roll_out(Env& env, const std::string& env_name, const json& episode) {
  if (!episode.is_object()) throw Error("is not a JSON object");
  const std::uint64_t seed = read_seed(episode);
  const auto steps = episode.find("steps");
  if (steps == episode.end()) throw Error("missing \"steps\"");
  if (!steps->is_array()) throw Error("steps is not an array");

  Observation observation = env.reset(seed);
  if (const auto initial = episode.find("initial_state"); initial != episode.end()) {
    StateRestorable* restorable = env.restorable();
    if (!restorable) {
      throw Error(
          fmt::format("{} cannot restore a state, so initial_state is not accepted; "
                      "replay the episode from its seed alone",
                      env_name));
    }
    restorable->set_state(read_initial_state(*initial, env_name, env.state().size()));
    observation = env.current_observation();
  }

  std::string out = "{\"initial_state\":";
  append_array(out, env.state());
  out += ",\"initial_obs\":";
  append_array(out, observation);
  out += ",\"steps\":[";
  for (std::size_t k = 0; k < steps->size(); ++k) {
    int action = 0;
    try {
      action = read_action((*steps)[k], env.action_space(), env_name);
    } catch (const Error& e) {
      throw Error(fmt::format("step {}: {}", k + 1, e.what()));
    }
    const StepResult result = env.step(action);
    if (k > 0) out += ',';
    out += "{\"obs\":";
    append_array(out, result.observation);
    out += ",\"state\":";
    append_array(out, env.state());
    out += ",\"reward\":";
    append_number(out, result.reward);
    out += ",\"terminated\":";
    append_bool(out, result.terminated);
    out += ",\"truncated\":";
    append_bool(out, result.truncated);
    out += '}';
  }
  out += "]}";
  return out;
}

}  // namespace

void run_rollout(const std::string& env_name, const EnvOptions& options, std::istream& in,
                 std::ostream& out) {
  const auto env = make_env(env_name, options);
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string result;
    try {
      result = roll_out(*env, env_name, parse_json_line(line));
    } catch (const Error& e) {
      throw Error(fmt::format("line {}: {}", line_number, e.what()));
    }
    out << result << '\n' << std::flush;
  }
}

}  // namespace hdrl

#include "hdrl/experiment/aggregate_json.hpp"

#include <fmt/format.h>

#include <fstream>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

template <typename T>
nlohmann::json json_of(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

// null, or a key that is missing, is no value.
template <typename T>
std::optional<T> optional_of(const nlohmann::json& value) {
  return value.is_null() ? std::nullopt : std::optional<T>(value.get<T>());
}

nlohmann::json configuration_json(const Configuration& configuration) {
  return {
      {"variant", configuration.variant}, {"algo", configuration.algo}, {"env", configuration.env}};
}

Configuration configuration_from_json(const nlohmann::json& json) {
  return {json.at("variant").get<std::string>(), json.at("algo").get<std::string>(),
          json.at("env").get<std::string>()};
}

nlohmann::json metric_json(const MetricSummary& metric) {
  const Spread& spread = metric.spread;
  return {{"n", spread.n},
          {"mean", spread.mean},
          {"sd", json_of(spread.sd)},
          {"ci95", {json_of(spread.ci95_low), json_of(spread.ci95_high)}},
          {"median", spread.median},
          {"values", metric.values}};
}

MetricSummary metric_from_json(const nlohmann::json& json) {
  const nlohmann::json& ci95 = json.at("ci95");
  return {.spread = {.n = json.at("n").get<int>(),
                     .mean = json.at("mean").get<double>(),
                     .median = json.at("median").get<double>(),
                     .sd = optional_of<double>(json.at("sd")),
                     .ci95_low = optional_of<double>(ci95.at(0)),
                     .ci95_high = optional_of<double>(ci95.at(1))},
          .values = json.at("values").get<std::vector<double>>()};
}

nlohmann::json group_json(const GroupSummary& group) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, metric] : group.metrics) metrics[name] = metric_json(metric);
  return {{"variant", group.variant}, {"value", json_of(group.value)}, {"algo", group.algo},
          {"env", group.env},         {"trials", group.seeds.size()},  {"seeds", group.seeds},
          {"metrics", metrics}};
}

// What aggregate.csv and the plots read of a group, so that a damaged file is named here rather
// than failing later.
void require_group_shape(const nlohmann::json& group) {
  for (const char* key : {"variant", "algo", "env"}) {
    if (!group.at(key).is_string()) throw Error(fmt::format("a group's \"{}\" is not text", key));
  }
  if (!group.contains("value") || !group.at("seeds").is_array() ||
      !group.at("metrics").is_object()) {
    throw Error("a group lacks its value, seeds or metrics");
  }
  const std::string name = name_of(configuration_from_json(group));
  if (group.at("trials") != group["seeds"].size()) {
    throw Error(fmt::format("{}'s trials are not as many as its seeds", name));
  }
  for (const auto& [metric, spread] : group.at("metrics").items()) {
    const bool well_formed = spread.at("n").is_number_integer() && spread.at("mean").is_number() &&
                             (spread.at("sd").is_number() || spread.at("sd").is_null()) &&
                             spread.at("ci95").is_array() && spread.at("ci95").size() == 2 &&
                             spread.at("median").is_number() && spread.at("values").is_array();
    if (!well_formed) throw Error(fmt::format("{}'s {} is not a spread", name, metric));
  }
}

GroupSummary group_from_json(const nlohmann::json& json) {
  require_group_shape(json);
  GroupSummary group{.variant = json["variant"].get<std::string>(),
                     .value = optional_of<double>(json["value"]),
                     .algo = json["algo"].get<std::string>(),
                     .env = json["env"].get<std::string>(),
                     .seeds = json["seeds"].get<std::vector<std::uint64_t>>(),
                     .metrics = {}};
  for (const auto& [name, metric] : json["metrics"].items()) {
    group.metrics.emplace(name, metric_from_json(metric));
  }
  return group;
}

}  // namespace

nlohmann::json to_json(const Aggregate& aggregate) {
  nlohmann::json json = {{"experiment", aggregate.experiment},
                         {"description", aggregate.description},
                         {"quick", aggregate.quick},
                         {"seeds", aggregate.seeds},
                         {"variable", aggregate.variable},
                         {"baseline", aggregate.baseline},
                         {"plots", aggregate.plots},
                         {"algos", aggregate.algos},
                         {"envs", aggregate.envs},
                         {"groups", nlohmann::json::array()},
                         {"left_out", nlohmann::json::array()}};
  // Written only for other seeds than the tuning ones, as the aggregates before it were.
  if (aggregate.first_seed != 0) json["first_seed"] = aggregate.first_seed;
  if (aggregate.episodes) json["episodes"] = *aggregate.episodes;
  if (aggregate.steps) json["steps"] = *aggregate.steps;
  if (aggregate.solve) {
    json["solve"] = {{"return", aggregate.solve->min_return}, {"count", aggregate.solve->count}};
  }
  for (const auto& group : aggregate.groups) json["groups"].push_back(group_json(group));
  for (const auto& configuration : aggregate.left_out) {
    json["left_out"].push_back(configuration_json(configuration));
  }
  return json;
}

Aggregate aggregate_from_json(const nlohmann::json& json) {
  if (!json.is_object() || !json.contains("groups") || !json["groups"].is_array()) {
    throw Error("not an experiment's aggregate (no \"groups\")");
  }
  try {
    Aggregate aggregate{
        .experiment = json.at("experiment").get<std::string>(),
        .description = json.at("description").get<std::string>(),
        .quick = json.at("quick").get<bool>(),
        .seeds = json.at("seeds").get<int>(),
        .first_seed = json.value("first_seed", 0),
        .episodes = optional_of<long long>(json.value("episodes", nlohmann::json())),
        .steps = optional_of<long long>(json.value("steps", nlohmann::json())),
        .solve = std::nullopt,
        .variable = json.at("variable").get<std::string>(),
        .baseline = json.at("baseline").get<std::string>(),
        .plots = json.at("plots").get<std::vector<std::string>>(),
        .algos = json.value("algos", std::vector<std::string>()),
        .envs = json.value("envs", std::vector<std::string>()),
        .groups = {},
        .left_out = {}};
    if (const nlohmann::json solve = json.value("solve", nlohmann::json()); !solve.is_null()) {
      aggregate.solve = {solve.at("return").get<double>(), solve.at("count").get<long long>()};
    }
    for (const auto& group : json["groups"]) aggregate.groups.push_back(group_from_json(group));
    for (const auto& configuration : json.value("left_out", nlohmann::json::array())) {
      aggregate.left_out.push_back(configuration_from_json(configuration));
    }
    return aggregate;
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("a malformed aggregate: {}", e.what()));
  }
}

Aggregate read_aggregate(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("cannot read '{}'", file.string()));
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("'{}' is not JSON: {}", file.string(), e.what()));
  }
  try {
    return aggregate_from_json(json);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", file.string(), e.what()));
  }
}

}  // namespace hdrl

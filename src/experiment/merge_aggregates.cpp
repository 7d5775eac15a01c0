#include "hdrl/experiment/merge_aggregates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "hdrl/error.hpp"
#include "hdrl/experiment/aggregate.hpp"

namespace hdrl {
namespace {

// Times depend on the machine and its load; every other metric is a function of the trial's
// settings and seed alone.
constexpr std::array<std::string_view, 4> kTimeMetrics = {"wall_seconds", "us_per_step",
                                                          "seconds_per_episode", "speedup"};

bool is_time(const std::string& metric) {
  return std::find(kTimeMetrics.begin(), kTimeMetrics.end(), metric) != kTimeMetrics.end();
}

std::string group_name(const nlohmann::json& configuration) {
  const std::string variant = configuration["variant"].get<std::string>();
  return fmt::format("{}{} on {}", variant == "default" ? "" : variant + " ",
                     configuration["algo"].get<std::string>(),
                     configuration["env"].get<std::string>());
}

void require_same_sizes(const nlohmann::json& newer, const nlohmann::json& earlier,
                        const std::string& source) {
  for (const char* key : {"experiment", "quick", "seeds", "episodes", "steps", "solve"}) {
    const nlohmann::json mine = newer.value(key, nlohmann::json());
    const nlohmann::json theirs = earlier.value(key, nlohmann::json());
    if (mine != theirs) {
      throw Error(fmt::format("{}: its {} is {}, this run's is {}: not the same experiment's "
                              "results, so they cannot be merged",
                              source, key, theirs.dump(), mine.dump()));
    }
  }
}

// Seed by seed, every result but the times.
void require_agreement(const nlohmann::json& newer, const nlohmann::json& earlier) {
  const nlohmann::json& seeds = newer["seeds"];
  const nlohmann::json& earlier_seeds = earlier.at("seeds");
  for (const auto& [metric, spread] : newer["metrics"].items()) {
    if (is_time(metric)) continue;
    const nlohmann::json& earlier_metrics = earlier.at("metrics");
    const auto earlier_metric = earlier_metrics.find(metric);
    if (earlier_metric == earlier_metrics.end()) continue;
    const nlohmann::json& values = spread["values"];
    const nlohmann::json& earlier_values = earlier_metric->at("values");
    // Metrics with a value for every seed only: solved_episode skips unsolved runs.
    if (values.size() != seeds.size() || earlier_values.size() != earlier_seeds.size()) continue;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const auto at = std::find(earlier_seeds.begin(), earlier_seeds.end(), seeds[i]);
      if (at == earlier_seeds.end()) continue;
      const auto& theirs = earlier_values.at(static_cast<std::size_t>(at - earlier_seeds.begin()));
      if (values[i] != theirs) {
        throw Error(fmt::format(
            "{} seed {} has {} = {}, this run has {}: the trials differ (another build or "
            "other settings), so they cannot be merged",
            group_name(newer), seeds[i].dump(), metric, theirs.dump(), values[i].dump()));
      }
    }
  }
}

// What aggregate_csv and the plots read of a group, so that a damaged file is named here rather
// than failing later.
void require_group_shape(const nlohmann::json& group) {
  for (const char* key : {"variant", "algo", "env"}) {
    if (!group.at(key).is_string()) throw Error(fmt::format("a group's \"{}\" is not text", key));
  }
  if (!group.contains("value") || !group.at("seeds").is_array() || !group.at("metrics").is_object()) {
    throw Error("a group lacks its value, seeds or metrics");
  }
  for (const auto& [metric, spread] : group.at("metrics").items()) {
    const bool well_formed =
        spread.at("n").is_number_integer() && spread.at("mean").is_number() &&
        (spread.at("sd").is_number() || spread.at("sd").is_null()) &&
        spread.at("ci95").is_array() && spread.at("ci95").size() == 2 &&
        spread.at("median").is_number() && spread.at("values").is_array();
    if (!well_formed) throw Error(fmt::format("{}'s {} is not a spread", group_name(group), metric));
  }
}

}  // namespace

nlohmann::json merge_aggregates(const ExperimentSpec& spec, nlohmann::json newer,
                                const nlohmann::json& earlier, const std::string& source) {
  for (const char* curve_plot : {"return_vs_episode", "return_vs_time"}) {
    if (std::find(spec.plots.begin(), spec.plots.end(), curve_plot) != spec.plots.end()) {
      throw Error(fmt::format("experiment '{}' plots learning curves, which {} does not carry: "
                              "run all its trials in one directory instead",
                              spec.name, source));
    }
  }
  if (!earlier.is_object() || !earlier.contains("groups") || !earlier["groups"].is_array()) {
    throw Error(fmt::format("{}: not an experiment's aggregate (no \"groups\")", source));
  }
  require_same_sizes(newer, earlier, source);

  nlohmann::json groups = nlohmann::json::array();
  try {
    for (const auto& configuration : configurations(spec)) {
      auto of_this = [&](const nlohmann::json& group) { return is_group_of(group, configuration); };
      const auto mine = std::find_if(newer["groups"].begin(), newer["groups"].end(), of_this);
      const auto theirs = std::find_if(earlier["groups"].begin(), earlier["groups"].end(), of_this);
      if (mine != newer["groups"].end()) {
        if (theirs != earlier["groups"].end()) require_agreement(*mine, *theirs);
        groups.push_back(*mine);
      } else if (theirs != earlier["groups"].end()) {
        require_group_shape(*theirs);
        groups.push_back(*theirs);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: a malformed aggregate: {}", source, e.what()));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", source, e.what()));
  }
  newer["left_out"] = left_out(spec, groups);
  newer["groups"] = std::move(groups);
  return newer;
}

}  // namespace hdrl

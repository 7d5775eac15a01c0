#include "hdrl/experiment/merge_aggregates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>
#include <string_view>

#include "hdrl/error.hpp"
#include "hdrl/experiment/aggregate_json.hpp"

namespace hdrl {
namespace {

// Times depend on the machine and its load; every other metric is a function of the trial's
// settings and seed alone.
constexpr std::array<std::string_view, 4> kTimeMetrics = {"wall_seconds", "us_per_step",
                                                          "seconds_per_episode", "speedup"};

bool is_time(const std::string& metric) {
  return std::find(kTimeMetrics.begin(), kTimeMetrics.end(), metric) != kTimeMetrics.end();
}

// Compared as aggregate.json has them, so that a message shows each as the file does.
void require_same_sizes(const Aggregate& newer, const Aggregate& earlier,
                        const std::string& source) {
  const nlohmann::json mine_json = to_json(newer);
  const nlohmann::json theirs_json = to_json(earlier);
  for (const char* key :
       {"experiment", "quick", "seeds", "first_seed", "episodes", "steps", "solve"}) {
    const nlohmann::json mine = mine_json.value(key, nlohmann::json());
    const nlohmann::json theirs = theirs_json.value(key, nlohmann::json());
    if (mine != theirs) {
      throw Error(
          fmt::format("{}: its {} is {}, this run's is {}: not the same experiment's "
                      "results, so they cannot be merged",
                      source, key, theirs.dump(), mine.dump()));
    }
  }
}

// Seed by seed, every result but the times.
void require_agreement(const GroupSummary& newer, const GroupSummary& earlier,
                       const std::string& source) {
  for (const auto& [metric, summary] : newer.metrics) {
    if (is_time(metric)) continue;
    const auto earlier_metric = earlier.metrics.find(metric);
    if (earlier_metric == earlier.metrics.end()) continue;
    const std::vector<double>& values = summary.values;
    const std::vector<double>& earlier_values = earlier_metric->second.values;
    // Metrics with a value for every seed only: solved_episode skips unsolved runs.
    if (values.size() != newer.seeds.size() || earlier_values.size() != earlier.seeds.size()) {
      continue;
    }
    for (std::size_t i = 0; i < newer.seeds.size(); ++i) {
      const auto at = std::find(earlier.seeds.begin(), earlier.seeds.end(), newer.seeds[i]);
      if (at == earlier.seeds.end()) continue;
      const double theirs = earlier_values.at(static_cast<std::size_t>(at - earlier.seeds.begin()));
      if (values[i] != theirs) {
        throw Error(fmt::format(
            "{}: {} seed {} has {} = {}, this run has {}: the trials differ (another build or "
            "other settings), so they cannot be merged",
            source, name_of(newer.configuration()), newer.seeds[i], metric,
            nlohmann::json(theirs).dump(), nlohmann::json(values[i]).dump()));
      }
    }
  }
}

}  // namespace

Aggregate only_algorithms(Aggregate aggregate, const std::vector<std::string>& algos) {
  if (algos.empty()) return aggregate;
  std::erase_if(aggregate.groups, [&](const GroupSummary& group) {
    return std::find(algos.begin(), algos.end(), group.algo) == algos.end();
  });
  return aggregate;
}

Aggregate merge_aggregates(const ExperimentSpec& spec, Aggregate newer, const Aggregate& earlier,
                           const std::string& source) {
  for (const char* curve_plot : {"return_vs_episode", "return_vs_time"}) {
    if (std::find(spec.plots.begin(), spec.plots.end(), curve_plot) != spec.plots.end()) {
      throw Error(
          fmt::format("experiment '{}' plots learning curves, which {} does not carry: "
                      "run all its trials in one directory instead",
                      spec.name, source));
    }
  }
  require_same_sizes(newer, earlier, source);

  std::vector<GroupSummary> groups;
  for (const Configuration& configuration : configurations(spec)) {
    auto of_this = [&](const GroupSummary& group) {
      return group.configuration() == configuration;
    };
    const auto mine = std::find_if(newer.groups.begin(), newer.groups.end(), of_this);
    const auto theirs = std::find_if(earlier.groups.begin(), earlier.groups.end(), of_this);
    if (mine != newer.groups.end()) {
      if (theirs != earlier.groups.end()) require_agreement(*mine, *theirs, source);
      groups.push_back(*mine);
    } else if (theirs != earlier.groups.end()) {
      groups.push_back(*theirs);
    }
  }
  newer.left_out = left_out(spec, groups);
  newer.groups = std::move(groups);
  return newer;
}

}  // namespace hdrl

#include "hdrl/experiment/aggregate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "hdrl/error.hpp"
#include "hdrl/experiment/aggregate_json.hpp"
#include "hdrl/experiment/statistics.hpp"
#include "hdrl/run/moving_average.hpp"
#include "hdrl/run/run_recorder.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

double parse_number(std::string_view text, const fs::path& file, int line) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) {
    throw Error(fmt::format("{}:{}: '{}' is not a number", file.string(), line, text));
  }
  return value;
}

std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t comma; (comma = line.find(',')) != std::string_view::npos;) {
    fields.push_back(line.substr(0, comma));
    line.remove_prefix(comma + 1);
  }
  fields.push_back(line);
  return fields;
}

// Columns are found by name, so that a file with furthest_state and one without both read.
void read_episodes(const fs::path& file, TrialResult& result) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("cannot read '{}'", file.string()));
  std::string header;
  if (!std::getline(in, header)) throw Error(fmt::format("{}:1: no header", file.string()));
  const std::vector<std::string_view> names = fields_of(header);
  auto column = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end()) return std::nullopt;
    return static_cast<std::size_t>(found - names.begin());
  };
  auto required_column = [&](std::string_view name) {
    if (const auto found = column(name)) return *found;
    throw Error(
        fmt::format("{}:1: the header '{}' has no column '{}'", file.string(), header, name));
  };
  const std::size_t return_column = required_column("return");
  const std::size_t wall_column = required_column("wall_seconds");
  const std::optional<std::size_t> furthest_column = column(kFurthestStateColumn);
  std::string line;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string_view> fields = fields_of(line);
    if (fields.size() != names.size()) {
      throw Error(fmt::format("{}:{}: expected {} fields, got {}", file.string(), number,
                              names.size(), fields.size()));
    }
    result.returns.push_back(parse_number(fields[return_column], file, number));
    result.wall_seconds.push_back(parse_number(fields[wall_column], file, number));
    if (furthest_column) {
      result.furthest_states.push_back(parse_number(fields[*furthest_column], file, number));
    }
  }
}

// The quantities summarised per trial; a trial without a value (an unsolved run's solved
// episode) is left out of that metric's spread.
std::map<std::string, double> trial_metrics(const TrialResult& result) {
  const nlohmann::json& summary = result.summary;
  const double wall = summary.at("wall_seconds").get<double>();
  const auto steps = summary.at("total_steps").get<double>();
  const auto episodes = summary.at("episodes").get<double>();
  std::map<std::string, double> metrics{
      {"wall_seconds", wall},
      {"total_steps", steps},
      {"episodes", episodes},
      {"us_per_step", 1e6 * wall / std::max(steps, 1.0)},
      {"cumulative_return", std::accumulate(result.returns.begin(), result.returns.end(), 0.0)},
      {"seconds_per_episode", wall / std::max(episodes, 1.0)},
  };
  if (!result.returns.empty())
    metrics["final_return"] = moving_average_curve(result.returns).back();
  if (!result.furthest_states.empty()) {
    metrics["furthest_state"] =
        *std::max_element(result.furthest_states.begin(), result.furthest_states.end());
  }
  if (summary.contains("solved_episode")) {
    const bool solved = !summary["solved_episode"].is_null();
    metrics["solved"] = solved ? 1.0 : 0.0;
    if (solved) metrics["solved_episode"] = summary["solved_episode"].get<double>();
  }
  return metrics;
}

struct Group {
  const Variant* variant;
  std::string algo;
  std::string env;
  std::vector<const TrialResult*> trials;
};

std::vector<Group> group_results(const ExperimentSpec& spec,
                                 const std::vector<TrialResult>& results) {
  std::vector<Group> groups;
  for (const auto& result : results) {
    const Trial& trial = result.trial;
    auto same = [&](const Group& group) {
      return group.variant->name == trial.variant && group.algo == trial.algo &&
             group.env == trial.env;
    };
    auto found = std::find_if(groups.begin(), groups.end(), same);
    if (found == groups.end()) {
      const auto variant = std::find_if(spec.variants.begin(), spec.variants.end(),
                                        [&](const Variant& v) { return v.name == trial.variant; });
      if (variant == spec.variants.end()) {
        throw Error(fmt::format("trial of unknown variant '{}'", trial.variant));
      }
      groups.push_back({&*variant, trial.algo, trial.env, {}});
      found = std::prev(groups.end());
    }
    found->trials.push_back(&result);
  }
  return groups;
}

// Per seed: the baseline variant's time per step over this one's, for the same algorithm,
// environment and seed.
std::vector<double> speedups(const Group& group, const std::vector<Group>& groups,
                             const std::string& baseline) {
  std::vector<double> ratios;
  const auto base = std::find_if(groups.begin(), groups.end(), [&](const Group& other) {
    return other.variant->name == baseline && other.algo == group.algo && other.env == group.env;
  });
  if (base == groups.end()) return ratios;
  for (const TrialResult* trial : group.trials) {
    for (const TrialResult* reference : base->trials) {
      if (reference->trial.seed != trial->trial.seed) continue;
      ratios.push_back(trial_metrics(*reference).at("us_per_step") /
                       trial_metrics(*trial).at("us_per_step"));
    }
  }
  return ratios;
}

GroupSummary summary_of(const Group& group, const std::vector<Group>& groups,
                        const std::string& baseline) {
  std::map<std::string, std::vector<double>> values;
  for (const TrialResult* trial : group.trials) {
    for (const auto& [name, value] : trial_metrics(*trial)) values[name].push_back(value);
  }
  if (!baseline.empty()) {
    if (auto ratios = speedups(group, groups, baseline); !ratios.empty()) {
      values["speedup"] = std::move(ratios);
    }
  }
  GroupSummary summary{.variant = group.variant->name,
                       .value = group.variant->value,
                       .algo = group.algo,
                       .env = group.env,
                       .seeds = {},
                       .metrics = {}};
  for (const TrialResult* trial : group.trials) summary.seeds.push_back(trial->trial.seed);
  for (auto& [name, list] : values) {
    const Spread spread = spread_of(list);
    summary.metrics[name] = {spread, std::move(list)};
  }
  return summary;
}

std::string csv_number(const std::optional<double>& value) {
  return value ? fmt::format("{:.6g}", *value) : std::string();
}

std::string aggregate_csv(const Aggregate& aggregate) {
  std::ostringstream out;
  out << "variant,value,algo,env,metric,n,mean,sd,ci95_low,ci95_high,median\n";
  for (const auto& group : aggregate.groups) {
    for (const auto& [name, metric] : group.metrics) {
      const Spread& spread = metric.spread;
      out << fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{}\n", group.variant, csv_number(group.value), group.algo,
          group.env, name, spread.n, csv_number(spread.mean), csv_number(spread.sd),
          csv_number(spread.ci95_low), csv_number(spread.ci95_high), csv_number(spread.median));
    }
  }
  return out.str();
}

// Episode e's row aggregates the trials that lasted at least e episodes (n says how many).
std::string curves_csv(const std::vector<Group>& groups) {
  std::ostringstream out;
  out << "variant,algo,env,episode,n,mean,sd,ci95_low,ci95_high,wall_seconds_mean\n";
  for (const auto& group : groups) {
    std::vector<std::vector<double>> curves;
    std::size_t longest = 0;
    for (const TrialResult* trial : group.trials) {
      curves.push_back(moving_average_curve(trial->returns));
      longest = std::max(longest, curves.back().size());
    }
    for (std::size_t e = 0; e < longest; ++e) {
      std::vector<double> values;
      double wall = 0.0;
      for (std::size_t t = 0; t < curves.size(); ++t) {
        if (e >= curves[t].size()) continue;
        values.push_back(curves[t][e]);
        wall += group.trials[t]->wall_seconds[e];
      }
      const Spread spread = spread_of(values);
      out << fmt::format("{},{},{},{},{},{:.6g},{},{},{},{:.6g}\n", group.variant->name, group.algo,
                         group.env, e + 1, spread.n, spread.mean, csv_number(spread.sd),
                         csv_number(spread.ci95_low), csv_number(spread.ci95_high),
                         wall / static_cast<double>(spread.n));
    }
  }
  return out.str();
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = fs::path(path).concat(".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << text;
    if (!out) throw Error(fmt::format("cannot write '{}'", temporary.string()));
  }
  fs::rename(temporary, path);
}

}  // namespace

TrialResult read_trial_result(const fs::path& experiment_directory, const Trial& trial) {
  TrialResult result{.trial = trial};
  const fs::path directory = experiment_directory / trial.directory();
  const fs::path summary_file = directory / "summary.json";
  std::ifstream summary(summary_file);
  if (!summary) throw Error(fmt::format("cannot read '{}'", summary_file.string()));
  try {
    result.summary = nlohmann::json::parse(summary);
    for (const char* key : {"wall_seconds", "total_steps", "episodes"}) {
      if (!result.summary.at(key).is_number())
        throw Error(fmt::format("'{}' is not a number", key));
    }
  } catch (const std::exception& e) {
    throw Error(fmt::format("'{}' is not a run summary: {}", summary_file.string(), e.what()));
  }
  read_episodes(directory / "episodes.csv", result);
  return result;
}

std::vector<double> moving_average_curve(const std::vector<double>& returns) {
  MovingAverage average(kAverageWindow);
  std::vector<double> curve;
  curve.reserve(returns.size());
  for (const double value : returns) {
    average.add(value);
    curve.push_back(average.mean());
  }
  return curve;
}

std::string name_of(const Configuration& configuration) {
  return fmt::format("{}{} on {}",
                     configuration.variant == "default" ? "" : configuration.variant + " ",
                     configuration.algo, configuration.env);
}

std::vector<Configuration> configurations(const ExperimentSpec& spec) {
  std::vector<Configuration> list;
  for (const Trial& trial : spec.trials()) {
    const Configuration configuration{trial.variant, trial.algo, trial.env};
    if (std::find(list.begin(), list.end(), configuration) == list.end()) {
      list.push_back(configuration);
    }
  }
  return list;
}

std::vector<Configuration> left_out(const ExperimentSpec& spec,
                                    const std::vector<GroupSummary>& groups) {
  std::vector<Configuration> missing;
  for (const auto& configuration : configurations(spec)) {
    if (std::none_of(groups.begin(), groups.end(), [&](const GroupSummary& group) {
          return group.configuration() == configuration;
        })) {
      missing.push_back(configuration);
    }
  }
  return missing;
}

Aggregate aggregate(const ExperimentSpec& spec, const std::vector<TrialResult>& results,
                    bool quick) {
  const std::vector<Group> groups = group_results(spec, results);
  Aggregate aggregate{.experiment = spec.name,
                      .description = spec.description,
                      .quick = quick,
                      .seeds = spec.seeds,
                      .first_seed = spec.first_seed,
                      .episodes = spec.episodes,
                      .steps = spec.steps,
                      .solve = spec.solve,
                      .variable = spec.variable,
                      .baseline = spec.baseline,
                      .plots = spec.plots,
                      .algos = spec.algos,
                      .envs = spec.envs,
                      .groups = {},
                      .left_out = {}};
  for (const auto& group : groups) {
    aggregate.groups.push_back(summary_of(group, groups, spec.baseline));
  }
  aggregate.left_out = left_out(spec, aggregate.groups);
  return aggregate;
}

void write_aggregate(const Aggregate& aggregate, const ExperimentSpec& spec,
                     const std::vector<TrialResult>& results, const fs::path& directory) {
  write_atomically(directory / "aggregate.json", to_json(aggregate).dump(2) + "\n");
  write_atomically(directory / "aggregate.csv", aggregate_csv(aggregate));
  write_atomically(directory / "curves.csv", curves_csv(group_results(spec, results)));
}

}  // namespace hdrl

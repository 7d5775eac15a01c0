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

void read_episodes(const fs::path& file, TrialResult& result) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("cannot read '{}'", file.string()));
  std::string line;
  if (!std::getline(in, line) || line != kEpisodesHeader) {
    throw Error(fmt::format("{}:1: expected the header '{}'", file.string(), kEpisodesHeader));
  }
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string_view> fields;
    std::string_view rest = line;
    for (std::size_t comma; (comma = rest.find(',')) != std::string_view::npos;) {
      fields.push_back(rest.substr(0, comma));
      rest.remove_prefix(comma + 1);
    }
    fields.push_back(rest);
    if (fields.size() != 5) {
      throw Error(fmt::format("{}:{}: expected 5 fields, got {}", file.string(), number,
                              fields.size()));
    }
    result.returns.push_back(parse_number(fields[1], file, number));
    result.wall_seconds.push_back(parse_number(fields[4], file, number));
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
      {"cumulative_return",
       std::accumulate(result.returns.begin(), result.returns.end(), 0.0)},
      {"seconds_per_episode", wall / std::max(episodes, 1.0)},
  };
  if (!result.returns.empty()) metrics["final_return"] = moving_average_curve(result.returns).back();
  if (summary.contains("solved_episode")) {
    const bool solved = !summary["solved_episode"].is_null();
    metrics["solved"] = solved ? 1.0 : 0.0;
    if (solved) metrics["solved_episode"] = summary["solved_episode"].get<double>();
  }
  return metrics;
}

nlohmann::json optional_number(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json spread_json(const std::vector<double>& values) {
  const Spread spread = spread_of(values);
  return {{"n", spread.n},
          {"mean", spread.mean},
          {"sd", optional_number(spread.sd)},
          {"ci95", {optional_number(spread.ci95_low), optional_number(spread.ci95_high)}},
          {"median", spread.median},
          {"values", values}};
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

nlohmann::json group_json(const Group& group, const std::vector<Group>& groups,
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
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, list] : values) metrics[name] = spread_json(list);
  std::vector<std::uint64_t> seeds;
  for (const TrialResult* trial : group.trials) seeds.push_back(trial->trial.seed);
  return {{"variant", group.variant->name},
          {"value", group.variant->value ? nlohmann::json(*group.variant->value)
                                         : nlohmann::json(nullptr)},
          {"algo", group.algo},
          {"env", group.env},
          {"trials", group.trials.size()},
          {"seeds", seeds},
          {"metrics", metrics}};
}

std::string csv_number(const nlohmann::json& value) {
  return value.is_null() ? std::string() : fmt::format("{:.6g}", value.get<double>());
}

std::string aggregate_csv(const nlohmann::json& aggregate) {
  std::ostringstream out;
  out << "variant,value,algo,env,metric,n,mean,sd,ci95_low,ci95_high,median\n";
  for (const auto& group : aggregate["groups"]) {
    for (const auto& [name, spread] : group["metrics"].items()) {
      out << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", group["variant"].get<std::string>(),
                         csv_number(group["value"]), group["algo"].get<std::string>(),
                         group["env"].get<std::string>(), name, spread["n"].get<int>(),
                         csv_number(spread["mean"]), csv_number(spread["sd"]),
                         csv_number(spread["ci95"][0]), csv_number(spread["ci95"][1]),
                         csv_number(spread["median"]));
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
      out << fmt::format("{},{},{},{},{},{:.6g},{},{},{},{:.6g}\n", group.variant->name,
                         group.algo, group.env, e + 1, spread.n, spread.mean,
                         csv_number(optional_number(spread.sd)),
                         csv_number(optional_number(spread.ci95_low)),
                         csv_number(optional_number(spread.ci95_high)),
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
      if (!result.summary.at(key).is_number()) throw Error(fmt::format("'{}' is not a number", key));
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

nlohmann::json configurations(const ExperimentSpec& spec) {
  nlohmann::json list = nlohmann::json::array();
  for (const Trial& trial : spec.trials()) {
    const nlohmann::json configuration = {
        {"variant", trial.variant}, {"algo", trial.algo}, {"env", trial.env}};
    if (std::find(list.begin(), list.end(), configuration) == list.end()) {
      list.push_back(configuration);
    }
  }
  return list;
}

bool is_group_of(const nlohmann::json& group, const nlohmann::json& configuration) {
  return group.at("variant") == configuration.at("variant") &&
         group.at("algo") == configuration.at("algo") && group.at("env") == configuration.at("env");
}

nlohmann::json left_out(const ExperimentSpec& spec, const nlohmann::json& groups) {
  nlohmann::json missing = nlohmann::json::array();
  for (const auto& configuration : configurations(spec)) {
    if (std::none_of(groups.begin(), groups.end(), [&](const nlohmann::json& group) {
          return is_group_of(group, configuration);
        })) {
      missing.push_back(configuration);
    }
  }
  return missing;
}

nlohmann::json aggregate(const ExperimentSpec& spec, const std::vector<TrialResult>& results,
                         bool quick) {
  const std::vector<Group> groups = group_results(spec, results);
  nlohmann::json json = {
      {"experiment", spec.name}, {"description", spec.description}, {"quick", quick},
      {"seeds", spec.seeds},     {"variable", spec.variable},       {"baseline", spec.baseline},
      {"plots", spec.plots},     {"algos", spec.algos},             {"envs", spec.envs},
      {"groups", nlohmann::json::array()}};
  if (spec.episodes) json["episodes"] = *spec.episodes;
  if (spec.steps) json["steps"] = *spec.steps;
  if (spec.solve) json["solve"] = {{"return", spec.solve->min_return}, {"count", spec.solve->count}};
  for (const auto& group : groups) json["groups"].push_back(group_json(group, groups, spec.baseline));
  json["left_out"] = left_out(spec, json["groups"]);
  return json;
}

void write_aggregate(const nlohmann::json& aggregate, const ExperimentSpec& spec,
                     const std::vector<TrialResult>& results, const fs::path& directory) {
  write_atomically(directory / "aggregate.json", aggregate.dump(2) + "\n");
  write_atomically(directory / "aggregate.csv", aggregate_csv(aggregate));
  write_atomically(directory / "curves.csv", curves_csv(group_results(spec, results)));
}

}  // namespace hdrl

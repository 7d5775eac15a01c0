#include "hdrl/experiment/experiment_spec.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <iterator>
#include <set>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/task_defaults.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

// The plots scripts/plot_experiment.py knows how to draw.
const std::vector<std::string_view> kPlotKinds{
    "return_vs_episode", "return_vs_time", "final_return",  "final_vs_value", "step_time",
    "solved_vs_length",  "chain_cost",     "solve_vs_size", "frontier"};

// Names become directory names: keep them to one path component of plain characters.
bool is_plain_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
                  c == '=';
         });
}

class TableReader {
 public:
  TableReader(const toml::table& table, std::string file) : table_(table), file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::node* node, std::string_view message) const {
    const auto line = node ? node->source().begin.line : table_.source().begin.line;
    throw Error(fmt::format("{}:{}: {}", file_, line, message));
  }

  void allow_only(std::initializer_list<std::string_view> keys) const {
    for (const auto& [key, node] : table_) {
      if (std::find(keys.begin(), keys.end(), key.str()) == keys.end()) {
        fail(&node, fmt::format("unknown key '{}' (keys: {})", key.str(), fmt::join(keys, ", ")));
      }
    }
  }

  std::optional<std::string> text(std::string_view key) const {
    const toml::node* node = table_.get(key);
    if (!node) return std::nullopt;
    if (!node->is_string()) fail(node, fmt::format("'{}' must be a string", key));
    return node->as_string()->get();
  }

  std::optional<long long> positive(std::string_view key) const {
    const toml::node* node = table_.get(key);
    if (!node) return std::nullopt;
    if (!node->is_integer() || node->as_integer()->get() <= 0) {
      fail(node, fmt::format("'{}' must be a positive whole number", key));
    }
    return node->as_integer()->get();
  }

  std::optional<double> number(std::string_view key) const {
    const toml::node* node = table_.get(key);
    if (!node) return std::nullopt;
    if (auto value = node->value<double>(); value && std::isfinite(*value)) return value;
    fail(node, fmt::format("'{}' must be a finite number", key));
  }

  std::optional<std::vector<std::string>> texts(std::string_view key) const {
    const toml::node* node = table_.get(key);
    if (!node) return std::nullopt;
    const toml::array* array = node->as_array();
    if (!array || array->empty() || !array->is_homogeneous(toml::node_type::string)) {
      fail(node, fmt::format("'{}' must be a non-empty list of strings", key));
    }
    std::vector<std::string> values;
    for (const auto& item : *array) values.push_back(item.as_string()->get());
    return values;
  }

  const toml::table* table(std::string_view key) const {
    const toml::node* node = table_.get(key);
    if (node && !node->is_table()) fail(node, fmt::format("'{}' must be a table", key));
    return node ? node->as_table() : nullptr;
  }

  const toml::array* tables(std::string_view key) const {
    const toml::node* node = table_.get(key);
    if (!node) return nullptr;
    const toml::array* array = node->as_array();
    if (!array || !array->is_homogeneous(toml::node_type::table)) {
      fail(node, fmt::format("'{}' must be a list of tables ([[{}]])", key, key));
    }
    return array;
  }

  TableReader nested(const toml::table& table) const { return {table, file_}; }

 private:
  const toml::table& table_;
  std::string file_;
};

// The keys that set a run's size; the [quick] table may override exactly these.
void read_size(const TableReader& reader, ExperimentSpec& spec) {
  if (auto v = reader.texts("algos")) spec.algos = *v;
  if (auto v = reader.texts("envs")) spec.envs = *v;
  if (auto v = reader.positive("episodes")) spec.episodes = *v, spec.steps.reset();
  if (auto v = reader.positive("steps")) spec.steps = *v, spec.episodes.reset();
  if (auto v = reader.positive("seeds")) spec.seeds = static_cast<int>(*v);
}

// Variant::config's "{task}" for `env`: Chain-20's file is Chain's.
std::string task_of(const std::string& env) {
  const std::string registered = registered_name(env);
  return registered == env ? env
                           : registered.substr(0, registered.size() - std::string("-N").size());
}

fs::path config_file_for(const fs::path& pattern, const std::string& env) {
  std::string path = pattern.string();
  const std::string placeholder = "{task}";
  if (const auto at = path.find(placeholder); at != std::string::npos) {
    path.replace(at, placeholder.size(), task_of(env));
  }
  return path;
}

// directory: the experiment file's, which a variant's config path is relative to.
Variant read_variant(const TableReader& reader, const fs::path& directory) {
  reader.allow_only({"name", "config", "set", "algos", "value"});
  Variant variant;
  variant.name = reader.text("name").value_or("");
  if (!is_plain_name(variant.name)) {
    reader.fail(nullptr, fmt::format("variant name '{}' must be non-empty letters, digits and "
                                     "- _ . = only",
                                     variant.name));
  }
  if (auto config = reader.text("config")) variant.config = directory / *config;
  variant.sets = reader.texts("set").value_or(std::vector<std::string>{});
  variant.algos = reader.texts("algos").value_or(std::vector<std::string>{});
  variant.value = reader.number("value");
  return variant;
}

// Everything a trial would reject, rejected before the first trial starts.
void check(const ExperimentSpec& spec, const std::string& file) {
  auto fail = [&](const std::string& message) {
    throw Error(fmt::format("{}: {}", file, message));
  };
  if (spec.algos.empty() || spec.envs.empty()) fail("'algos' and 'envs' are required");
  if (spec.episodes.has_value() == spec.steps.has_value()) {
    fail("give exactly one of 'episodes' and 'steps'");
  }
  for (const auto& env : spec.envs) {
    if (!is_plain_name(env)) fail(fmt::format("environment name '{}' is not a plain name", env));
    try {
      make_env(env, {});
    } catch (const Error& e) {
      fail(e.what());
    }
  }
  std::set<std::string> names;
  for (const auto& variant : spec.variants) {
    if (!names.insert(variant.name).second) fail(fmt::format("variant '{}' twice", variant.name));
    for (const auto& algo : variant.algos) {
      if (std::find(spec.algos.begin(), spec.algos.end(), algo) == spec.algos.end()) {
        fail(fmt::format("variant '{}' names algorithm '{}', which is not in 'algos'", variant.name,
                         algo));
      }
    }
  }
  std::vector<Trial> trials;
  try {
    trials = spec.trials();  // reads the variants' config files
  } catch (const Error& e) {
    fail(e.what());
  }
  for (const auto& trial : trials) {
    // One check per configuration, whichever seeds it runs.
    if (trial.seed != static_cast<std::uint64_t>(spec.first_seed)) continue;
    try {
      training_config(trial.algo, trial.env, {}, trial.sets);  // what the trial would run with
    } catch (const Error& e) {
      fail(fmt::format("variant '{}', {}: {}", trial.variant, trial.algo, e.what()));
    }
  }
  if (!spec.baseline.empty() && !names.contains(spec.baseline)) {
    fail(fmt::format("baseline '{}' is not one of the variants", spec.baseline));
  }
  for (const auto& plot : spec.plots) {
    if (std::find(kPlotKinds.begin(), kPlotKinds.end(), plot) == kPlotKinds.end()) {
      fail(fmt::format("unknown plot '{}' (plots: {})", plot, fmt::join(kPlotKinds, ", ")));
    }
  }
}

}  // namespace

fs::path Trial::directory() const {
  return fs::path("trials") / variant / algo / env / fmt::format("seed-{}", seed);
}

std::vector<std::string> Trial::train_arguments() const {
  std::vector<std::string> args{
      "train", "--algo", algo, "--env", env, "--seed", std::to_string(seed)};
  if (episodes) args.insert(args.end(), {"--episodes", std::to_string(*episodes)});
  if (steps) args.insert(args.end(), {"--steps", std::to_string(*steps)});
  for (const auto& assignment : sets) args.insert(args.end(), {"--set", assignment});
  if (evaluation) {
    args.insert(args.end(), {"--eval-every", std::to_string(evaluation->every_steps),
                             "--eval-episodes", std::to_string(evaluation->episodes)});
  }
  if (solve) {
    args.insert(args.end(), {"--solve-return", fmt::format("{}", solve->min_return),
                             "--solve-count", std::to_string(solve->count)});
  }
  return args;
}

std::vector<Trial> ExperimentSpec::trials() const {
  std::vector<Trial> all;
  for (const auto& variant : variants) {
    for (const auto& algo : algos) {
      if (!variant.algos.empty() &&
          std::find(variant.algos.begin(), variant.algos.end(), algo) == variant.algos.end()) {
        continue;
      }
      for (const auto& env : envs) {
        std::vector<std::string> trial_sets;
        if (variant.config) {
          trial_sets = toml_file_as_assignments(config_file_for(*variant.config, env),
                                                {.selected = algo, .known = all_algorithms()});
        }
        trial_sets.insert(trial_sets.end(), sets.begin(), sets.end());
        trial_sets.insert(trial_sets.end(), variant.sets.begin(), variant.sets.end());
        for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
          all.push_back({.variant = variant.name,
                         .algo = algo,
                         .env = env,
                         .seed = static_cast<std::uint64_t>(seed),
                         .sets = trial_sets,
                         .episodes = episodes,
                         .steps = steps,
                         .solve = solve,
                         .evaluation = evaluation});
        }
      }
    }
  }
  return all;
}

ExperimentSpec load_experiment(const fs::path& directory, const std::string& name, bool quick) {
  const fs::path path = directory / (name + ".toml");
  if (!is_plain_name(name) || !fs::is_regular_file(path)) {
    const auto known = experiment_names(directory);
    throw Error(fmt::format("no experiment '{}' in {} (experiments there: {})", name,
                            directory.string(),
                            known.empty() ? "none" : fmt::format("{}", fmt::join(known, ", "))));
  }
  toml::table table;
  try {
    table = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: malformed TOML: {}", path.string(), e.source().begin.line,
                            e.description()));
  }
  const TableReader reader(table, path.string());
  reader.allow_only({"description", "set", "algos", "envs", "episodes", "steps", "seeds", "jobs",
                     "solve", "evaluation", "variants", "baseline", "variable", "plots", "quick"});
  ExperimentSpec spec;
  spec.name = name;
  spec.description = reader.text("description").value_or("");
  spec.sets = reader.texts("set").value_or(std::vector<std::string>{});
  read_size(reader, spec);
  if (auto jobs = reader.positive("jobs")) spec.jobs = static_cast<int>(*jobs);
  if (const toml::table* solve = reader.table("solve")) {
    const TableReader solve_reader = reader.nested(*solve);
    solve_reader.allow_only({"return", "count"});
    const auto min_return = solve_reader.number("return");
    const auto count = solve_reader.positive("count");
    if (!min_return || !count) solve_reader.fail(nullptr, "'solve' needs 'return' and 'count'");
    spec.solve = SolveRule{*min_return, *count};
  }
  if (const toml::table* evaluation = reader.table("evaluation")) {
    const TableReader evaluation_reader = reader.nested(*evaluation);
    evaluation_reader.allow_only({"every", "episodes"});
    const auto every = evaluation_reader.positive("every");
    const auto episodes = evaluation_reader.positive("episodes");
    if (!every || !episodes) {
      evaluation_reader.fail(nullptr, "'evaluation' needs 'every' (steps) and 'episodes'");
    }
    spec.evaluation =
        EvaluationPlan{.every_steps = *every, .episodes = static_cast<int>(*episodes)};
  }
  if (const toml::array* variants = reader.tables("variants")) {
    for (const auto& node : *variants) {
      spec.variants.push_back(read_variant(reader.nested(*node.as_table()), directory));
    }
  }
  if (spec.variants.empty()) spec.variants.push_back({.name = "default"});
  spec.baseline = reader.text("baseline").value_or("");
  spec.variable = reader.text("variable").value_or("");
  spec.plots = reader.texts("plots").value_or(std::vector<std::string>{});
  if (const toml::table* quick_table = reader.table("quick"); quick && quick_table) {
    const TableReader quick_reader = reader.nested(*quick_table);
    quick_reader.allow_only({"algos", "envs", "episodes", "steps", "seeds"});
    read_size(quick_reader, spec);
  }
  check(spec, path.string());
  return spec;
}

namespace {

// The members of `all` that `wanted` names, in all's order; every wanted name must be one.
std::vector<std::string> subset(const std::vector<std::string>& all,
                                const std::vector<std::string>& wanted, std::string_view what,
                                const std::string& experiment) {
  if (wanted.empty()) return all;
  for (const auto& name : wanted) {
    if (std::find(all.begin(), all.end(), name) == all.end()) {
      throw Error(fmt::format("experiment '{}' has no {} '{}' (it has: {})", experiment, what, name,
                              fmt::join(all, ", ")));
    }
  }
  std::vector<std::string> kept;
  std::copy_if(all.begin(), all.end(), std::back_inserter(kept), [&](const std::string& name) {
    return std::find(wanted.begin(), wanted.end(), name) != wanted.end();
  });
  return kept;
}

}  // namespace

void keep_only(ExperimentSpec& spec, const std::vector<std::string>& algos,
               const std::vector<std::string>& envs, const std::vector<std::string>& variants) {
  spec.algos = subset(spec.algos, algos, "algorithm", spec.name);
  spec.envs = subset(spec.envs, envs, "environment", spec.name);
  std::vector<std::string> variant_names;
  for (const Variant& variant : spec.variants) variant_names.push_back(variant.name);
  const std::vector<std::string> kept = subset(variant_names, variants, "variant", spec.name);
  std::erase_if(spec.variants, [&](const Variant& variant) {
    return std::find(kept.begin(), kept.end(), variant.name) == kept.end();
  });
}

std::vector<std::string> experiment_names(const fs::path& directory) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace hdrl

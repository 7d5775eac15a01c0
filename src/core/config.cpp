#include "hdrl/config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <type_traits>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
// C++20 deduces this itself; clang 14 (the fuzz build's compiler) needs it spelled out.
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

std::vector<ConfigKey> make_keys() {
  return {
      {"dim", &Config::dim, "HDC: hypervector dimensionality D", Range{1, 1 << 20}},
      {"ensemble_size", &Config::ensemble_size,
       "number of sub-models k (1 for QHD and DDQN; TDQN/BDQN: k separate networks)",
       Range{1, 1024}},
      {"prior_scale", &Config::prior_scale,
       "HDC: sigma, the size of the fixed priors, in the unit prior_unit names; TDQN/BDQN: beta, "
       "the weight of a fixed random prior network added to each Q, already in Q units "
       "(prior_unit does not apply); 0 = no prior",
       Range{0, kInf, false, true}},
      {"prior_unit", &Config::prior_unit,
       "HDC: what prior_scale measures: q = the spread of a sub-model's prior Q-value over "
       "states, the same at every D (the default); element = the sd of each prior hypervector "
       "element (the paper's text read literally), a spread of prior_scale / sqrt(2D)"},
      {"mask_prob", &Config::mask_prob, "p, Bernoulli probability of the bootstrap mask",
       Range{0, 1, true, false}},
      {"model_init", &Config::model_init,
       "HDC: initial model hypervectors, N(0,1) entries or zeros"},
      {"bias_phase", &Config::bias_phase,
       "HDC: the encoder's fixed random phase offset b ~ U[0, 2pi)", std::monostate{}},
      {"resample", &Config::resample,
       "when the acting sub-model is re-drawn: every step (TQHD, TDQN) or every episode (BQHD, "
       "BDQN)"},
      {"learning_rate", &Config::learning_rate,
       "eta, step size of the TD update (Eq. 4); the DQNs: Adam's learning rate",
       Range{0, kInf, true, true}},
      {"learning_rate_decay", &Config::learning_rate_decay,
       "steps of the linear decay of the step from learning_rate to learning_rate x "
       "learning_rate_final_ratio, as epsilon decays",
       Range{0, 1 << 30}, "0"},
      {"learning_rate_final_ratio", &Config::learning_rate_final_ratio,
       "the step's final size as a fraction of learning_rate, reached after learning_rate_decay "
       "steps; 1 = a constant step",
       Range{0, 1}, "1"},
      {"gamma", &Config::gamma, "discount", Range{0, 1}},
      {"n_step", &Config::n_step,
       "transitions in a TD target: r_t + gamma r_t+1 + ... + gamma^(n-1) r_t+n-1 + gamma^n "
       "max_a Q(s_t+n, a), cut short where the episode ends; 1 = the one-step target of Eq. 4",
       Range{1, 1000}, "1"},
      {"batch_size", &Config::batch_size, "transitions per training update", Range{1, 1 << 16}},
      {"learning_starts", &Config::learning_starts,
       "environment steps before the first training update (the updates wait for a full "
       "minibatch as well); 0 = from the first full minibatch",
       Range{0, 1 << 30}},
      {"learning_starts_unit",
       &Config::learning_starts_unit,
       "unit of learning_starts: steps, or episodes (no update until that many episodes have "
       "ended, the same warm-up in episodes at every episode length)",
       {},
       "steps"},
      {"train_every", &Config::train_every, "environment steps between training updates",
       Range{1, 1 << 20}},
      {"gradient_steps", &Config::gradient_steps,
       "training updates made each time one is due (every train_every steps), each on a minibatch "
       "of its own",
       Range{1, 1 << 16}},
      {"target_sync", &Config::target_sync, "period of the delayed-model (target) copy",
       Range{1, 1 << 30}},
      {"target_sync_unit", &Config::target_sync_unit, "unit of target_sync"},
      {"replay_capacity", &Config::replay_capacity, "transitions kept in the replay buffer",
       Range{1, 1 << 28}},
      {"epsilon_start", &Config::epsilon_start, "epsilon-greedy: initial exploration rate",
       Range{0, 1}},
      {"epsilon_decay", &Config::epsilon_decay,
       "epsilon-greedy: steps of the linear decay from epsilon_start to epsilon_min",
       Range{0, 1 << 30}},
      {"epsilon_min", &Config::epsilon_min, "epsilon-greedy: final exploration rate", Range{0, 1}},
      {"obs_scale", &Config::obs_scale,
       "HDC: scale of the observation before encoding (the encoder's bandwidth): one value per "
       "entry, or one value for every entry, each >= 0 (0 leaves the entry out); empty = none; the "
       "DQNs ignore it",
       std::monostate{}},
      {"hidden_sizes", &Config::hidden_sizes,
       "DQNs: widths of the hidden ReLU layers of each network, input to output", std::monostate{}},
      {"max_grad_norm", &Config::max_grad_norm,
       "DQNs: each network's gradient is scaled down to this L2 norm before Adam's step when it "
       "is longer (torch's clip_grad_norm_, network by network); 0 = no clipping; the HDC agents "
       "ignore it",
       Range{0, kInf, false, true}},
      {"threads", &Config::threads,
       "DQNs: LibTorch's threads (1 measures every algorithm per core; HDC is single-threaded)",
       Range{1, 256}},
      // Table 1's switches. They change how fast the HDC agent runs, not what it learns, except
      // mask_draw (the mask's distribution over transitions) when mask_prob < 1.
      {"pre_encode", &Config::pre_encode,
       "HDC (Table 1 pre-encoding): true = each state is encoded once, to act in it, and its "
       "features are kept with its transition, so training never re-encodes; costs "
       "replay_capacity x 2 states x 2D floats of memory; false = the minibatch's states are "
       "encoded at every update; the DQNs ignore it",
       std::monostate{}},
      {"batch_encode", &Config::batch_encode,
       "HDC (Table 1 batching): true = the 2B states of a minibatch are encoded in one batched "
       "call, false = one call per state; the same results; irrelevant with pre_encode = true; "
       "the DQNs ignore it",
       std::monostate{}},
      {"mask_draw", &Config::mask_draw,
       "HDC (Table 1 mask): a bootstrap mask drawn for every stored transition (step) or one per "
       "sub-model at the start of each episode for all its transitions (episode, the unoptimised "
       "original); alike when mask_prob = 1; the DQNs ignore it"},
      {"stacked", &Config::stacked,
       "HDC (Table 1 stacking): true = the k sub-models in one (m*k) x 2D matrix, evaluated and "
       "trained in the same matrix products; false = each sub-model in its own products, one "
       "after another; the same results up to float rounding; the DQNs ignore it",
       std::monostate{}},
      {"bf16_products", &Config::bf16_products,
       "HDC: the minibatch's Q-values (the online and target estimates of the update) from "
       "bfloat16 operands with float sums, on CPUs with AVX512_BF16 (elsewhere an error): "
       "operands rounded to 8 bits of mantissa, so other results than float's; acting and the "
       "update stay float; the DQNs ignore it",
       std::monostate{}, "false"},
  };
}

const ConfigKey& find_key(std::string_view name) {
  for (const auto& key : config_keys()) {
    if (key.name == name) return key;
  }
  std::vector<std::string_view> names;
  for (const auto& key : config_keys()) names.push_back(key.name);
  throw Error(
      fmt::format("unknown config key '{}' (known keys: {})", name, fmt::join(names, ", ")));
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

double parse_double(std::string_view key, std::string_view text) {
  text = trim(text);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
    throw Error(fmt::format("config key '{}': '{}' is not a number", key, text));
  }
  return value;
}

int parse_int(std::string_view key, std::string_view text) {
  text = trim(text);
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size() ||
      value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    throw Error(fmt::format("config key '{}': '{}' is not an integer", key, text));
  }
  return static_cast<int>(value);
}

bool parse_bool(std::string_view key, std::string_view text) {
  text = trim(text);
  if (text == "true") return true;
  if (text == "false") return false;
  throw Error(fmt::format("config key '{}': '{}' is not true or false", key, text));
}

// "a,b,c" or "[a,b,c]", each item read by parse_item (parse_double or parse_int).
template <class T>
std::vector<T> parse_list(std::string_view key, std::string_view text,
                          T (*parse_item)(std::string_view, std::string_view)) {
  text = trim(text);
  if (text.starts_with('[') && text.ends_with(']')) text = text.substr(1, text.size() - 2);
  std::vector<T> values;
  if (trim(text).empty()) return values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const auto item =
        text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    values.push_back(parse_item(key, item));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return values;
}

template <class Choice>
std::string choices_text() {
  std::vector<std::string_view> names;
  for (const auto& entry : choice_names(Choice{})) names.push_back(entry.name);
  return fmt::format("{}", fmt::join(names, " | "));
}

template <class Choice>
Choice parse_choice(std::string_view key, std::string_view text) {
  for (const auto& entry : choice_names(Choice{})) {
    if (entry.name == text) return entry.value;
  }
  throw Error(
      fmt::format("config key '{}' = '{}' is not one of {}", key, text, choices_text<Choice>()));
}

std::string toml_type_error(std::string_view key, std::string_view wanted,
                            const toml::source_region& where) {
  return fmt::format("{}:{}: config key '{}' needs {}", where.path ? *where.path : "config",
                     where.begin.line, key, wanted);
}

void set_from_toml(Config& config, const ConfigKey& key, const toml::node& node) {
  const auto where = node.source();
  std::visit(
      Overloaded{
          [&](int Config::*field) {
    // Asked for an integer, toml++ casts a float node to one unchecked (undefined behaviour
    // beyond int64's range, found by the TOML fuzzer): only an integer node is read.
    if (!node.is_integer()) throw Error(toml_type_error(key.name, "an integer", where));
    const auto value = node.value<int64_t>();
    if (!value) throw Error(toml_type_error(key.name, "an integer", where));
    if (*value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max())
      throw Error(toml_type_error(key.name, "an integer that fits in 32 bits", where));
    config.*field = static_cast<int>(*value);
          },
          [&](double Config::*field) {
    const auto value = node.value<double>();
    if (!value) throw Error(toml_type_error(key.name, "a number", where));
    config.*field = *value;
          },
          [&](bool Config::*field) {
    const auto value = node.value<bool>();
    if (!node.is_boolean() || !value)
      throw Error(toml_type_error(key.name, "true or false", where));
    config.*field = *value;
          },
          [&]<class Choice>(Choice Config::*field)
            requires std::is_enum_v<Choice>
          {
            const auto value = node.value<std::string>();
            if (!node.is_string() || !value)
              throw Error(toml_type_error(key.name, "a string", where));
            config.*field = parse_choice<Choice>(key.name, *value);
}
,
    [&](std::vector<double> Config::*field) {
      const auto* array = node.as_array();
      if (array == nullptr) throw Error(toml_type_error(key.name, "an array of numbers", where));
      std::vector<double> values;
      for (const auto& element : *array) {
        const auto value = element.value<double>();
        if (!value) throw Error(toml_type_error(key.name, "an array of numbers", where));
        values.push_back(*value);
      }
      config.*field = std::move(values);
    },
    [&](std::vector<int> Config::*field) {
      const auto* array = node.as_array();
      if (array == nullptr || (!array->empty() && !array->is_homogeneous(toml::node_type::integer)))
        throw Error(toml_type_error(key.name, "an array of integers", where));
      std::vector<int> values;
      for (const auto& element : *array) {
        const auto value = *element.value<int64_t>();
        if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
          throw Error(toml_type_error(key.name, "integers that fit in 32 bits", where));
        values.push_back(static_cast<int>(value));
      }
      config.*field = std::move(values);
    },
}  // namespace
,
      key.field);
}  // namespace hdrl

std::string type_name(const ConfigField& field) {
  return std::visit(
      Overloaded{
          [](int Config::*) {
    return std::string("integer"); },
          [](double Config::*) {
    return std::string("number"); },
          [](bool Config::*) {
    return std::string("bool"); },
          []<class Choice>(Choice Config::*)
            requires std::is_enum_v<Choice>
          { return std::string("choice");
}
, [](std::vector<double> Config::*) { return std::string("list of numbers"); },
    [](std::vector<int> Config::*) { return std::string("list of integers"); },
},
      field);
}

std::string allowed_text(const ConfigKey& key) {
  std::string choices;
  std::visit(
      [&]<class Field>(Field Config::*) {
        if constexpr (std::is_enum_v<Field>) choices = choices_text<Field>();
      },
      key.field);
  if (!choices.empty()) return choices;
  return std::visit(Overloaded{
                        [](std::monostate) { return std::string(); },
                        [](const Range& range) {
                          return fmt::format("{}{}, {}{}", range.low_open ? '(' : '[', range.low,
                                             range.high, range.high_open ? ')' : ']');
                        },
                    },
                    key.allowed);
}

double numeric_value(const Config& config, const ConfigField& field) {
  if (const auto* as_int = std::get_if<int Config::*>(&field)) return config.**as_int;
  return config.*std::get<double Config::*>(field);
}

}  // namespace

const std::vector<ConfigKey>& config_keys() {
  static const std::vector<ConfigKey> keys = make_keys();
  return keys;
}

void set_key(Config& config, std::string_view key_name, std::string_view value) {
  const auto& key = find_key(key_name);
  std::visit(Overloaded{
                 [&](int Config::*field) {
    config.*field = parse_int(key.name, value); },
                 [&](double Config::*field) {
    config.*field = parse_double(key.name, value); },
                 [&](bool Config::*field) {
    config.*field = parse_bool(key.name, value); },
                 [&]<class Choice>(Choice Config::*field)
                   requires std::is_enum_v<Choice>
                 { config.*field = parse_choice<Choice>(key.name, trim(value));
}
,
    [&](std::vector<double> Config::*field) {
      config.*field = parse_list(key.name, value, parse_double);
    },
    [&](std::vector<int> Config::*field) {
      config.*field = parse_list(key.name, value, parse_int);
    },
},
             key.field);
}

void apply_assignment(Config& config, std::string_view assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos || trim(assignment.substr(0, equals)).empty()) {
    throw Error(fmt::format("--set '{}' is not of the form key=value", assignment));
  }
  set_key(config, trim(assignment.substr(0, equals)), assignment.substr(equals + 1));
}

namespace {

// Applies the top-level keys of `text`, then those of its table tables.selected; checks every
// other table. Returns the names of the keys it set, each once.
std::set<std::string> apply_toml(Config& config, std::string_view text,
                                 std::string_view source_name, const TomlTables& tables) {
  toml::table table;
  try {
    table = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source();
    throw Error(fmt::format("{}:{}:{}: malformed TOML: {}", source_name, where.begin.line,
                            where.begin.column, e.description()));
  }
  std::set<std::string> names;
  const toml::table* selected = nullptr;
  for (const auto& [name, node] : table) {
    if (const auto* section = node.as_table()) {
      if (std::ranges::find(tables.known, name.str()) == tables.known.end()) {
        throw Error(fmt::format(
            "{}:{}: table [{}] names no algorithm (tables: {})", source_name,
            node.source().begin.line, name.str(),
            tables.known.empty() ? "none here" : fmt::format("{}", fmt::join(tables.known, ", "))));
      }
      // Every table is checked, so that a typo in one for another algorithm is found now.
      Config unused;
      for (const auto& [key, value] : *section) set_from_toml(unused, find_key(key.str()), value);
      if (name.str() == tables.selected) selected = section;
      continue;
    }
    set_from_toml(config, find_key(name.str()), node);
    names.insert(std::string(name.str()));
  }
  if (selected == nullptr) return names;
  for (const auto& [key, value] : *selected) {
    set_from_toml(config, find_key(key.str()), value);
    names.insert(std::string(key.str()));
  }
  return names;
}

std::string read_config_file(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw Error(fmt::format("config file '{}' does not exist or is not a file", path.string()));
  }
  std::ifstream input(path);
  if (!input) throw Error(fmt::format("cannot read config file '{}'", path.string()));
  return {std::istreambuf_iterator<char>(input), std::istreambuf_iterator<char>()};
}

// A key's value in to_json's form, as set_key reads it back.
std::string assignment_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (!value.is_array()) return value.dump();
  std::vector<std::string> items;
  for (const auto& item : value) items.push_back(item.dump());
  return fmt::format("{}", fmt::join(items, ","));
}

}  // namespace

void apply_toml_text(Config& config, std::string_view text, std::string_view source_name,
                     const TomlTables& tables) {
  apply_toml(config, text, source_name, tables);
}

void apply_toml_file(Config& config, const std::filesystem::path& path, const TomlTables& tables) {
  apply_toml(config, read_config_file(path), path.string(), tables);
}

std::vector<std::string> toml_file_as_assignments(const std::filesystem::path& path,
                                                  const TomlTables& tables) {
  Config config;
  const std::set<std::string> names =
      apply_toml(config, read_config_file(path), path.string(), tables);
  const nlohmann::json values = to_json(config);
  std::vector<std::string> assignments;
  for (const auto& name : names) {
    assignments.push_back(fmt::format("{}={}", name, assignment_text(values.at(name))));
  }
  return assignments;
}

Config config_from_json(const nlohmann::json& values) {
  if (!values.is_object()) throw Error("a recorded config must be a JSON object");
  Config config;
  for (const auto& key : config_keys()) {
    const std::string name(key.name);
    if (values.contains(name)) {
      set_key(config, name, assignment_text(values[name]));
    } else if (!key.value_before_key.empty()) {
      set_key(config, name, key.value_before_key);
    } else {
      throw Error(fmt::format("the recorded config lacks key '{}'", name));
    }
  }
  for (const auto& item : values.items()) {
    const std::string& name = item.key();
    const bool known =
        std::ranges::any_of(config_keys(), [&](const ConfigKey& key) { return key.name == name; });
    if (!known) throw Error(fmt::format("the recorded config has an unknown key '{}'", name));
  }
  validate(config);
  return config;
}

void validate(const Config& config) {
  for (const auto& key : config_keys()) {
    if (const auto* range = std::get_if<Range>(&key.allowed)) {
      const double value = numeric_value(config, key.field);
      const bool below = range->low_open ? !(value > range->low) : !(value >= range->low);
      const bool above = range->high_open ? !(value < range->high) : !(value <= range->high);
      if (below || above) {
        throw Error(
            fmt::format("config key '{}' = {} is outside {}", key.name, value, allowed_text(key)));
      }
    }
  }
  // A scale is a bandwidth: 0 leaves an entry out of the encoding, and a negative one would
  // encode what its magnitude does, so it can only be a typing error.
  for (const double scale : config.obs_scale) {
    if (!std::isfinite(scale))
      throw Error("config key 'obs_scale' holds a value that is not finite");
    if (scale < 0) throw Error(fmt::format("config key 'obs_scale' holds {}, below 0", scale));
  }
  for (const int width : config.hidden_sizes) {
    if (width < 1 || width > (1 << 16)) {
      throw Error(fmt::format("config key 'hidden_sizes' holds {}, outside [1, 65536]", width));
    }
  }
  if (config.epsilon_min > config.epsilon_start) {
    throw Error(fmt::format("config key 'epsilon_min' = {} is above epsilon_start = {}",
                            config.epsilon_min, config.epsilon_start));
  }
}

nlohmann::json to_json(const Config& config) {
  nlohmann::json json = nlohmann::json::object();
  for (const auto& key : config_keys()) {
    std::visit(
        [&]<class Field>(Field Config::*field) {
          if constexpr (std::is_enum_v<Field>) {
            json[std::string(key.name)] = std::string(name_of(config.*field));
          } else {
            json[std::string(key.name)] = config.*field;
          }
        },
        key.field);
  }
  return json;
}

std::string describe_keys() {
  std::string text;
  for (const auto& key : config_keys()) {
    const auto allowed = allowed_text(key);
    text += fmt::format("  {:<18} {:<16} {}{}\n", key.name, type_name(key.field), key.meaning,
                        allowed.empty() ? "" : fmt::format(" ({})", allowed));
  }
  return text;
}

}  // namespace hdrl

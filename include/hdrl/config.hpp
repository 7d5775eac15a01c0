#pragma once

// Every hyperparameter of the HDC and DQN agents in one place. A run's config is built in layers:
// the defaults below, then the algorithm's preset, then the task's own defaults (as rl-zoo keeps
// a hyperparameter file per environment), then a TOML file (--config), then --set key=value.
// summary.json records the result. The key table (config_keys()) is the single source of the
// names, types, ranges and meanings used by validation, --help and the docs.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hdrl/choices.hpp"

namespace hdrl {

// What every learning agent has: the ensemble, the replay buffer, the TD update's step and
// discount, the step schedule (train, target copy, acting member) and epsilon-greedy acting.
struct CommonConfig {
  int ensemble_size = 10;
  double prior_scale = 5.0;
  double mask_prob = 1.0;
  Resample resample = Resample::episode;
  double learning_rate = 0.05;
  int learning_rate_decay = 0;
  double learning_rate_final_ratio = 1.0;  // 1: the step stays at learning_rate
  double gamma = 0.99;
  int n_step = 1;  // transitions in a TD target before its bootstrap
  int batch_size = 32;
  int learning_starts = 0;
  CountUnit learning_starts_unit = CountUnit::steps;
  int train_every = 1;
  int gradient_steps = 1;
  int target_sync = 100;
  CountUnit target_sync_unit = CountUnit::steps;
  int replay_capacity = 100000;
  double epsilon_start = 0.0;
  int epsilon_decay = 10000;
  double epsilon_min = 0.0;

  bool operator==(const CommonConfig&) const = default;
};

// The HDC agent's own keys: the encoder, the model and its edge optimisations (docs/method.md §5,
// the paper's Table 1), each a switch for the ablation; the defaults are the optimised agent.
struct HdcConfig {
  int dim = 2000;
  ModelInit model_init = ModelInit::normal;
  PriorUnit prior_unit = PriorUnit::q;
  bool bias_phase = true;
  std::vector<double> obs_scale;  // empty: observations are encoded as they are
  bool pre_encode = false;
  bool batch_encode = true;
  MaskDraw mask_draw = MaskDraw::per_transition;
  bool stacked = true;
  bool bf16_products = false;

  bool operator==(const HdcConfig&) const = default;
};

// The DQNs' own keys.
struct DqnConfig {
  std::vector<int> hidden_sizes{128, 256};  // hidden layers (docs/method.md §6)
  int threads = 1;                          // LibTorch's threads
  double max_grad_norm = 0;                 // 0: gradients are not clipped

  bool operator==(const DqnConfig&) const = default;
};

// A run's whole config; each agent reads the common part and its own.
struct Config : CommonConfig, HdcConfig, DqnConfig {
  bool operator==(const Config&) const = default;
};

// A closed or open interval; keys without one accept any value of their type.
struct Range {
  double low;
  double high;
  bool low_open = false;
  bool high_open = false;
};

// A key's member of Config (of one of its sections: the pointers convert to Config's).
using ConfigField =
    std::variant<int Config::*, double Config::*, bool Config::*, ModelInit Config::*,
                 Resample Config::*, CountUnit Config::*, MaskDraw Config::*, PriorUnit Config::*,
                 std::vector<double> Config::*, std::vector<int> Config::*>;

struct ConfigKey {
  std::string_view name;
  ConfigField field;
  std::string_view meaning;
  std::variant<std::monostate, Range> allowed{};  // a choice's values are its type's
  // For a key added after checkpoints existed: the value that does what builds before the key
  // did. A recorded config (a checkpoint, a summary.json) that lacks the key is read with it, so
  // that an older run resumes exactly; a key without one must be recorded.
  std::string_view value_before_key{};
};

const std::vector<ConfigKey>& config_keys();

// Overrides one key from its text form, as --set writes it ("0.5", "true", "normal",
// "2,2,20,3", "128,256"). Throws hdrl::Error naming the key for an unknown key, an unparsable
// value or a name that is none of its choices.
void set_key(Config& config, std::string_view key, std::string_view value);
// "key=value", as given to --set.
void apply_assignment(Config& config, std::string_view assignment);
// Which tables of a TOML file apply: a table holds keys for one algorithm alone (a zoo file keeps
// DDQN's epsilon-greedy schedule in [ddqn], so that BDQN, which acts greedily, shares the rest).
// The table named `selected` applies after the top-level keys; the others are checked and
// skipped. A table whose name is not among `known` is an error.
struct TomlTables {
  std::string_view selected;
  std::span<const std::string_view> known;
};

// Every key of a TOML file; an unknown key or table, a wrong type or malformed TOML is an error.
void apply_toml_file(Config& config, const std::filesystem::path& path,
                     const TomlTables& tables = {});
void apply_toml_text(Config& config, std::string_view text, std::string_view source_name,
                     const TomlTables& tables = {});
// The keys that a TOML file sets for tables.selected, as --set assignments ("key=value", each
// key once, with the value the file leaves it at): a file's settings in a form that a command
// line carries, so that an experiment trial's arguments hold the settings themselves, not a
// path. Checks the file as apply_toml_file does.
std::vector<std::string> toml_file_as_assignments(const std::filesystem::path& path,
                                                  const TomlTables& tables);

// Throws hdrl::Error naming the first key whose value is out of its range (a choice is checked
// as it is read).
void validate(const Config& config);

nlohmann::json to_json(const Config& config);
// to_json's inverse, for the config a checkpoint or a summary.json records. Throws hdrl::Error
// naming a key that is unknown, missing (unless it has a value_before_key) or has a value its
// type does not take, and validates.
Config config_from_json(const nlohmann::json& values);
// One line per key (name, type, allowed values, meaning), for --help and the docs.
std::string describe_keys();

}  // namespace hdrl

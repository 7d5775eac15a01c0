#pragma once

// Every hyperparameter of the HDC and DQN agents in one place. A run's config is built in layers:
// the defaults below, then the algorithm's preset, then the task's own defaults (as rl-zoo keeps
// a hyperparameter file per environment), then a TOML file (--config), then --set key=value.
// summary.json records the result. The key table (config_keys()) is the single source of the
// names, types, ranges and meanings used by validation, --help and the docs.

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hdrl {

struct Config {
  int dim = 2000;
  int ensemble_size = 10;
  double prior_scale = 5.0;
  double mask_prob = 1.0;
  std::string model_init = "normal";
  bool bias_phase = true;
  std::string resample = "episode";
  double learning_rate = 0.05;
  double gamma = 0.99;
  int batch_size = 32;
  int train_every = 1;
  int target_sync = 100;
  std::string target_sync_unit = "steps";
  int replay_capacity = 100000;
  double epsilon_start = 0.0;
  int epsilon_decay = 10000;
  double epsilon_min = 0.0;
  std::vector<double> obs_scale;            // empty: observations are encoded as they are
  std::vector<int> hidden_sizes{128, 256};  // the DQNs' hidden layers (docs/method.md §6)
  int threads = 1;                          // the DQNs' LibTorch threads
  // The HDC agent's edge optimisations (docs/method.md §5, the paper's Table 1), each a switch for
  // the ablation; the defaults are the optimised agent.
  bool pre_encode = false;
  bool batch_encode = true;
  std::string mask_draw = "step";
  bool stacked = true;

  bool operator==(const Config&) const = default;
};

// A closed or open interval; keys without one accept any value of their type.
struct Range {
  double low;
  double high;
  bool low_open = false;
  bool high_open = false;
};

using ConfigField =
    std::variant<int Config::*, double Config::*, bool Config::*, std::string Config::*,
                 std::vector<double> Config::*, std::vector<int> Config::*>;

struct ConfigKey {
  std::string_view name;
  ConfigField field;
  std::string_view meaning;
  std::variant<std::monostate, Range, std::vector<std::string_view>> allowed;
};

const std::vector<ConfigKey>& config_keys();

// The HDC algorithms and their presets over the defaults (docs/method.md §3, §4, §9).
const std::vector<std::string_view>& hdc_algorithms();
// The DQN baselines (docs/method.md §6); only a build with LibTorch can run them.
const std::vector<std::string_view>& dqn_algorithms();
// Every name --algo accepts, HDC first, for help texts and errors.
const std::vector<std::string_view>& all_algorithms();
Config preset_for(std::string_view algorithm);  // throws hdrl::Error for an unknown name

// Overrides one key from its text form, as --set writes it ("0.5", "true", "normal",
// "2,2,20,3", "128,256"). Throws hdrl::Error naming the key for an unknown key or an unparsable
// value.
void set_key(Config& config, std::string_view key, std::string_view value);
// "key=value", as given to --set.
void apply_assignment(Config& config, std::string_view assignment);
// Every key of a TOML file; an unknown key, a wrong type or malformed TOML is an error.
void apply_toml_file(Config& config, const std::filesystem::path& path);
void apply_toml_text(Config& config, std::string_view text, std::string_view source_name);

// Throws hdrl::Error naming the first key whose value is out of its range.
void validate(const Config& config);

nlohmann::json to_json(const Config& config);
// One line per key (name, type, allowed values, meaning), for --help and the docs.
std::string describe_keys();

}  // namespace hdrl

#include "hdrl/agents/algorithms.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hdrl/agents/dqn/make_dqn_agent.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

// docs/method.md §3: one zero-initialised model without prior, acting epsilon-greedy.
Config qhd_preset() {
  Config config;
  config.dim = 6000;
  config.ensemble_size = 1;
  config.prior_scale = 0.0;
  config.model_init = ModelInit::zero;
  config.epsilon_start = 1.0;
  config.epsilon_min = 0.05;
  return config;
}

Config hdc_ensemble_preset(Resample resample) {
  Config config;
  config.resample = resample;
  return config;
}

// docs/method.md §6, §9. DQN lr / batch / buffer 1e-3 / 64 / 1e5: proposed (common DQN
// practice); the target copy every 100 steps as for the HDC agents; hidden_sizes 128, 256 from
// the paper. No prior network, so that the paper's BDQN is what runs.
Config dqn_preset() {
  Config config;
  config.learning_rate = 1e-3;
  config.batch_size = 64;
  config.replay_capacity = 100000;
  config.target_sync = 100;
  config.target_sync_unit = CountUnit::steps;
  config.prior_scale = 0.0;
  return config;
}

// One network, epsilon 1 -> 0.05 over the first 10 000 steps as for QHD.
Config ddqn_preset() {
  Config config = dqn_preset();
  config.ensemble_size = 1;
  config.epsilon_start = 1.0;
  config.epsilon_decay = 10000;
  config.epsilon_min = 0.05;
  return config;
}

// k = 10 networks, every transition kept by every network (p = 1), greedy acting: the paper's
// BDQN, and TDQN re-drawing its acting network every step.
Config dqn_ensemble_preset(Resample resample) {
  Config config = dqn_preset();
  config.ensemble_size = 10;
  config.mask_prob = 1.0;
  config.epsilon_start = 0.0;
  config.epsilon_min = 0.0;
  config.resample = resample;
  return config;
}

std::unique_ptr<Agent> make_hdc_agent(const Config& config, int observation_size, int action_count,
                                      std::uint64_t seed) {
  return std::make_unique<HdcAgent>(config, observation_size, action_count, seed);
}

std::vector<std::string_view> names_of(const std::vector<Algorithm>& entries) {
  std::vector<std::string_view> names;
  for (const auto& entry : entries) names.push_back(entry.name);
  return names;
}

std::vector<std::string_view> names_in(AlgorithmFamily family) {
  std::vector<std::string_view> names;
  for (const auto& entry : algorithms()) {
    if (entry.family == family) names.push_back(entry.name);
  }
  return names;
}

}  // namespace

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> table{
      {"qhd", AlgorithmFamily::hdc, qhd_preset, make_hdc_agent},
      {"tqhd", AlgorithmFamily::hdc, [] { return hdc_ensemble_preset(Resample::step); },
       make_hdc_agent},
      {"bqhd", AlgorithmFamily::hdc, [] { return hdc_ensemble_preset(Resample::episode); },
       make_hdc_agent},
      {"ddqn", AlgorithmFamily::dqn, ddqn_preset, make_dqn_agent},
      {"tdqn", AlgorithmFamily::dqn, [] { return dqn_ensemble_preset(Resample::step); },
       make_dqn_agent},
      {"bdqn", AlgorithmFamily::dqn, [] { return dqn_ensemble_preset(Resample::episode); },
       make_dqn_agent},
  };
  return table;
}

const Algorithm& find_algorithm(std::string_view name) {
  for (const auto& entry : algorithms()) {
    if (entry.name == name) return entry;
  }
  throw Error(
      fmt::format("unknown algorithm '{}' (known: {})", name, fmt::join(all_algorithms(), ", ")));
}

const std::vector<std::string_view>& hdc_algorithms() {
  static const std::vector<std::string_view> names = names_in(AlgorithmFamily::hdc);
  return names;
}

const std::vector<std::string_view>& dqn_algorithms() {
  static const std::vector<std::string_view> names = names_in(AlgorithmFamily::dqn);
  return names;
}

const std::vector<std::string_view>& all_algorithms() {
  static const std::vector<std::string_view> names = names_of(algorithms());
  return names;
}

Config preset_for(std::string_view algorithm) { return find_algorithm(algorithm).preset(); }

std::unique_ptr<Agent> make_agent(std::string_view algorithm, const Config& config,
                                  int observation_size, int action_count, std::uint64_t seed) {
  return find_algorithm(algorithm).make(config, observation_size, action_count, seed);
}

}  // namespace hdrl

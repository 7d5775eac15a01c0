#pragma once

// The algorithms --algo accepts, declared once: each one's name, family and preset (its
// hyperparameters over the Config defaults). The family picks the agent that runs it
// (make_agent) and the task defaults that apply to it (task_defaults.hpp). A new algorithm of
// an existing family is one more entry here.

#include <string_view>
#include <vector>

#include "hdrl/config.hpp"

namespace hdrl {

enum class AlgorithmFamily {
  hdc,  // the HDC agent (docs/method.md §2-§5)
  dqn,  // the DQN baselines (docs/method.md §6); only a build with LibTorch can run them
};

struct Algorithm {
  std::string_view name;
  AlgorithmFamily family;
  Config (*preset)();
};

// Every algorithm, HDC first, in the order help texts and errors list them.
const std::vector<Algorithm>& algorithms();
// Throws hdrl::Error for an unknown name, listing the known ones.
const Algorithm& find_algorithm(std::string_view name);

// The names of one family's algorithms, and of all of them.
const std::vector<std::string_view>& hdc_algorithms();
const std::vector<std::string_view>& dqn_algorithms();
const std::vector<std::string_view>& all_algorithms();
// The named algorithm's preset; throws hdrl::Error for an unknown name.
Config preset_for(std::string_view algorithm);

}  // namespace hdrl

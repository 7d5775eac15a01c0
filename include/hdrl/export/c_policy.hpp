#pragma once

// A trained agent's greedy policy as plain C99 that needs nothing beyond libm, for boards that
// run no C++ runtime: for the HDC agents the encoder's Theta and phase offsets and the
// sub-models' hypervectors (their priors included, as Q uses them); for the DQNs every member's
// network and prior network. Its
//   int hdrl_policy_act(const float *observation);
// takes each sub-model's greedy action and returns the action most of them choose (ties to the
// lowest), as GreedyPolicy does. Weights are stored as float, or as int8 with one scale per row
// (a quarter of the size; actions may differ where two Q-values nearly tie).

#include <optional>
#include <string>

#include "hdrl/agent.hpp"

namespace hdrl {

enum class ExportPrecision { f32, int8 };

struct CPolicySource {
  std::string header;  // hdrl_policy.h
  std::string source;  // hdrl_policy.c
};

struct CPolicyOptions {
  ExportPrecision precision = ExportPrecision::f32;
  std::optional<int> member{};  // one sub-model acts alone instead of the vote
  std::string description;      // a line for the files' opening comment: what was trained
};

// Throws hdrl::Error for an agent without a model (a fixed policy), for a member outside its
// ensemble, or for a model that holds a value that is not finite.
CPolicySource export_c_policy(const Agent& agent, const CPolicyOptions& options);

}  // namespace hdrl

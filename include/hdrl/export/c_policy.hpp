#pragma once

// A trained HDC agent's greedy policy as plain C99 that needs nothing beyond libm, for boards
// that run no C++ runtime: the encoder's Theta and phase offsets, the sub-models' hypervectors
// (their priors included, as Q uses them), and
//   int hdrl_policy_act(const float *observation);
// which encodes the observation, takes each sub-model's greedy action and returns the action
// most of them choose (ties to the lowest), as GreedyPolicy does. The model is stored as float,
// or as int8 with one scale per row (a quarter of the size; actions may differ where two
// Q-values nearly tie).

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

// Throws hdrl::Error for an agent that is not an HDC agent (QHD, TQHD, BQHD), for a member
// outside its ensemble, or for a model that holds a value that is not finite.
CPolicySource export_c_policy(Agent& agent, const CPolicyOptions& options);

}  // namespace hdrl

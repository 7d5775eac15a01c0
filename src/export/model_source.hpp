#pragma once

// The part of an exported policy that depends on the kind of model. Every kind defines, in C,
//   static void member_q(int member, const float *input, float *q);
// which writes sub-model `member`'s Q-values for every action, and says how act() turns the
// observation into that input; the vote over the members is the same for all (c_policy.cpp).

#include <string>

#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/agents/network_ensemble.hpp"
#include "hdrl/export/c_policy.hpp"

namespace hdrl::c_export {

struct ModelSource {
  int observation_size = 0;
  int action_count = 0;
  int members = 0;           // the sub-models that vote
  std::string definitions;   // constants, arrays and member_q
  std::string input_length;  // of the `input` array act() fills, or empty: the observation
  std::string make_input;    // the statements of act() that fill it
};

// Throws hdrl::Error for a member outside the ensemble or a value that is not finite.
ModelSource hdc_model_source(const HdcAgent& agent, const CPolicyOptions& options);
ModelSource network_model_source(const NetworkEnsemble& ensemble, const CPolicyOptions& options);

}  // namespace hdrl::c_export

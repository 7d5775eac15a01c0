#include "hdrl/export/c_policy.hpp"

#include <fmt/format.h>

#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/agents/network_ensemble.hpp"
#include "hdrl/error.hpp"
#include "model_source.hpp"

namespace hdrl {
namespace {

c_export::ModelSource model_source(const Agent& agent, const CPolicyOptions& options) {
  if (const auto* hdc = dynamic_cast<const HdcAgent*>(&agent)) {
    return c_export::hdc_model_source(*hdc, options);
  }
  if (const auto* networks = dynamic_cast<const NetworkEnsembleSource*>(&agent)) {
    return c_export::network_model_source(networks->network_ensemble(), options);
  }
  throw Error("this agent has no model to export");
}

}  // namespace

CPolicySource export_c_policy(const Agent& agent, const CPolicyOptions& options) {
  const c_export::ModelSource model = model_source(agent, options);
  const std::string opening = fmt::format(
      "/* The greedy policy of an hdrl agent: {}.\n   Exported by `hdrl export` ({} weights). "
      "C99; needs libm only. */\n",
      options.description, options.precision == ExportPrecision::int8 ? "int8" : "float");
  const bool own_input = !model.input_length.empty();
  return {
      .header = fmt::format(
          "{}#ifndef HDRL_POLICY_H\n#define HDRL_POLICY_H\n\n"
          "#define HDRL_POLICY_OBSERVATION_SIZE {}\n#define HDRL_POLICY_ACTION_COUNT {}\n\n"
          "/* The action for `observation` (HDRL_POLICY_OBSERVATION_SIZE values): each "
          "sub-model's\n   greedy action, and the action most of them choose; ties go to the "
          "lowest action. */\nint hdrl_policy_act(const float *observation);\n\n"
          "/* The two sizes above, for a program that loads the policy as a shared library. */\n"
          "int hdrl_policy_observation_size(void);\nint hdrl_policy_action_count(void);\n\n"
          "#endif\n",
          opening, model.observation_size, model.action_count),
      .source = fmt::format(
          R"({opening}#include "hdrl_policy.h"

#include <math.h>

#define MEMBERS {members}

{definitions}
int hdrl_policy_observation_size(void) {{ return HDRL_POLICY_OBSERVATION_SIZE; }}

int hdrl_policy_action_count(void) {{ return HDRL_POLICY_ACTION_COUNT; }}

int hdrl_policy_act(const float *observation) {{
{input}  float q[HDRL_POLICY_ACTION_COUNT];
  int votes[HDRL_POLICY_ACTION_COUNT] = {{0}};
  int i, a, best_action = 0;
{make_input}  for (i = 0; i < MEMBERS; ++i) {{
    int best = 0;
    member_q(i, {input_name}, q);
    for (a = 1; a < HDRL_POLICY_ACTION_COUNT; ++a) {{
      if (q[a] > q[best]) best = a;
    }}
    ++votes[best];
  }}
  for (a = 1; a < HDRL_POLICY_ACTION_COUNT; ++a) {{
    if (votes[a] > votes[best_action]) best_action = a;
  }}
  return best_action;
}}
)",
          fmt::arg("opening", opening), fmt::arg("members", model.members),
          fmt::arg("definitions", model.definitions),
          fmt::arg("input", own_input ? fmt::format("  float input[{}];\n", model.input_length)
                                      : std::string()),
          fmt::arg("make_input", model.make_input),
          fmt::arg("input_name", own_input ? "input" : "observation")),
  };
}

}  // namespace hdrl

#include "hdrl/export/c_policy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

// Shortest round-trip text of each value, so that the C arrays hold the model's floats exactly.
// Floats keep their decimal point ("110.f", not the integer "110f" C would refuse).
template <typename Values>
std::string c_array(const Values& values) {
  std::string text;
  std::size_t count = 0;
  for (const auto value : values) {
    text += count % 8 == 0 ? "\n  " : " ";
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(value)>>) {
      text += fmt::format("{:#}f,", value);
    } else {
      text += fmt::format("{},", value);
    }
    ++count;
  }
  return text;
}

std::vector<float> flat(const RowMatrix& matrix) {
  return {matrix.data(), matrix.data() + matrix.size()};
}

void require_finite(const RowMatrix& matrix, const char* what) {
  if (!matrix.allFinite())
    throw Error(fmt::format("the agent's {} holds a value that is not finite", what));
}

// The model rows that act, in action-major order (row a * members + i), as C arrays.
std::string model_arrays(const RowMatrix& rows, ExportPrecision precision) {
  const auto width = rows.cols();
  if (precision == ExportPrecision::f32) {
    return fmt::format("static const float model[{}] = {{{}\n}};\n", rows.size(),
                       c_array(flat(rows)));
  }
  // int8: each row as round(w / scale), scale = max |w| / 127, so its largest entry keeps 7 bits.
  std::vector<float> scales;
  std::vector<int> quantised;
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    const float largest = rows.row(r).cwiseAbs().maxCoeff();
    const float scale = largest > 0 ? largest / 127.0F : 1.0F;
    scales.push_back(scale);
    for (Eigen::Index d = 0; d < width; ++d) {
      quantised.push_back(static_cast<int>(std::lround(rows(r, d) / scale)));
    }
  }
  return fmt::format(
      "static const float model_scale[{}] = {{{}\n}};\nstatic const signed char model[{}] = "
      "{{{}\n}};\n",
      rows.rows(), c_array(scales), rows.size(), c_array(quantised));
}

}  // namespace

CPolicySource export_c_policy(Agent& agent, const CPolicyOptions& options) {
  const auto* hdc = dynamic_cast<const HdcAgent*>(&agent);
  if (hdc == nullptr) {
    throw Error("only the HDC agents (qhd, tqhd, bqhd) export to C; the DQNs do not yet");
  }
  const PhasorEncoder& encoder = hdc->encoder();
  const StackedEnsemble& ensemble = hdc->ensemble();
  if (options.member && (*options.member < 0 || *options.member >= ensemble.members())) {
    throw Error(fmt::format("sub-model {} is outside the ensemble's 0..{}", *options.member,
                            ensemble.members() - 1));
  }
  require_finite(encoder.theta(), "encoder");
  require_finite(ensemble.weights(), "model");
  // One sub-model alone is an ensemble of one: only its rows are exported.
  RowMatrix rows = ensemble.weights();
  int members = ensemble.members();
  if (options.member) {
    rows.resize(ensemble.actions(), ensemble.weights().cols());
    for (int a = 0; a < ensemble.actions(); ++a) {
      rows.row(a) = ensemble.weights().row(ensemble.row(*options.member, a));
    }
    members = 1;
  }
  const bool int8 = options.precision == ExportPrecision::int8;
  const std::string opening = fmt::format(
      "/* The greedy policy of an hdrl agent: {}.\n   Exported by `hdrl export` ({} model). C99; "
      "needs libm only. */\n",
      options.description, int8 ? "int8" : "float");

  CPolicySource files;
  files.header = fmt::format(
      "{}#ifndef HDRL_POLICY_H\n#define HDRL_POLICY_H\n\n"
      "#define HDRL_POLICY_OBSERVATION_SIZE {}\n#define HDRL_POLICY_ACTION_COUNT {}\n\n"
      "/* The action for `observation` (HDRL_POLICY_OBSERVATION_SIZE values): each sub-model's\n"
      "   greedy action, and the action most of them choose; ties go to the lowest action. */\n"
      "int hdrl_policy_act(const float *observation);\n\n#endif\n",
      opening, encoder.input_size(), ensemble.actions());
  files.source = fmt::format(
      R"({opening}#include "hdrl_policy.h"

#include <math.h>

#define DIM {dim}
#define MEMBERS {members}

/* Theta (observation x DIM, the observation's scale folded in) and the phase offsets b: the
   state s is encoded as exp(i (s Theta + b)), kept as [cos | sin]. */
static const float theta[HDRL_POLICY_OBSERVATION_SIZE * DIM] = {{{theta}
}};
static const float phase_offset[DIM] = {{{bias}
}};
/* Row a * MEMBERS + i (of 2 * DIM values): sub-model i's hypervector for action a,
   [real | imaginary]. */
{model}
int hdrl_policy_act(const float *observation) {{
  float features[2 * DIM];
  int votes[HDRL_POLICY_ACTION_COUNT] = {{0}};
  int d, i, a, best_action = 0;
  for (d = 0; d < DIM; ++d) {{
    float phase = 0.0f;
    for (i = 0; i < HDRL_POLICY_OBSERVATION_SIZE; ++i) phase += observation[i] * theta[i * DIM + d];
    phase += phase_offset[d];
    features[d] = cosf(phase);
    features[DIM + d] = sinf(phase);
  }}
  for (i = 0; i < MEMBERS; ++i) {{
    int best = 0;
    float best_q = 0.0f;
    for (a = 0; a < HDRL_POLICY_ACTION_COUNT; ++a) {{
      float q = 0.0f;
      const int row = a * MEMBERS + i;
      for (d = 0; d < 2 * DIM; ++d) q += {term};
      {scaled}if (a == 0 || q > best_q) {{
        best = a;
        best_q = q;
      }}
    }}
    ++votes[best];
  }}
  for (a = 1; a < HDRL_POLICY_ACTION_COUNT; ++a) {{
    if (votes[a] > votes[best_action]) best_action = a;
  }}
  return best_action;
}}
)",
      fmt::arg("opening", opening), fmt::arg("dim", encoder.dim()), fmt::arg("members", members),
      fmt::arg("theta", c_array(flat(encoder.theta()))),
      fmt::arg("bias", c_array(std::vector<float>(encoder.bias().begin(), encoder.bias().end()))),
      fmt::arg("model", model_arrays(rows, options.precision)),
      fmt::arg("term", int8 ? "(float)model[row * 2 * DIM + d] * features[d]"
                            : "model[row * 2 * DIM + d] * features[d]"),
      fmt::arg("scaled", int8 ? "q *= model_scale[row];\n      " : ""));
  return files;
}

}  // namespace hdrl

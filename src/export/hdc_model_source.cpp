// An HDC agent in C: the encoder's Theta and phase offsets, and every sub-model's hypervectors
// (their priors included, as Q uses them).

#include <fmt/format.h>

#include <vector>

#include "c_arrays.hpp"
#include "hdrl/agents/agent_support.hpp"
#include "model_source.hpp"

namespace hdrl::c_export {
namespace {

std::span<const float> values_of(const RowMatrix& matrix) {
  return {matrix.data(), static_cast<std::size_t>(matrix.size())};
}

}  // namespace

ModelSource hdc_model_source(const HdcAgent& agent, const CPolicyOptions& options) {
  const PhasorEncoder& encoder = agent.encoder();
  const StackedEnsemble& ensemble = agent.ensemble();
  if (options.member) require_member(*options.member, ensemble.members());
  require_finite_values(values_of(encoder.theta()), "encoder");
  require_finite_values(values_of(ensemble.weights()), "model");
  // Row a * members + i: sub-model i's hypervector for action a; one sub-model alone is an
  // ensemble of one, and only its rows are exported.
  const int members = options.member ? 1 : ensemble.members();
  std::vector<std::span<const float>> rows;
  for (int a = 0; a < ensemble.actions(); ++a) {
    for (int i = 0; i < members; ++i) {
      const Eigen::Index row = ensemble.row(options.member.value_or(i), a);
      rows.emplace_back(&ensemble.weights()(row, 0),
                        static_cast<std::size_t>(ensemble.weights().cols()));
    }
  }
  const std::vector<float> bias(encoder.bias().begin(), encoder.bias().end());
  return {
      .observation_size = encoder.input_size(),
      .action_count = ensemble.actions(),
      .members = members,
      .definitions = fmt::format(
          R"(#define DIM {dim}

/* Theta (observation x DIM, the observation's scale folded in) and the phase offsets b: the
   state s is encoded as exp(i (s Theta + b)), kept as [cos | sin]. */
{theta}{bias}
/* Row a * MEMBERS + i (of 2 * DIM values): sub-model i's hypervector for action a,
   [real | imaginary]. */
{weights}
static void member_q(int member, const float *input, float *q) {{
  int a, d;
  for (a = 0; a < HDRL_POLICY_ACTION_COUNT; ++a) {{
    const int row = a * MEMBERS + member;
    float sum = 0.0f;
    for (d = 0; d < 2 * DIM; ++d) sum += {term} * input[d];
    q[a] = {scaled};
  }}
}}
)",
          fmt::arg("dim", encoder.dim()),
          fmt::arg("theta", float_array("theta", values_of(encoder.theta()))),
          fmt::arg("bias", float_array("phase_offset", bias)),
          fmt::arg("weights", weight_arrays(rows, options.precision)),
          fmt::arg("term", weight_term("row * 2 * DIM + d", options.precision)),
          fmt::arg("scaled", scaled_sum("sum", "row", options.precision))),
      .input_length = "2 * DIM",
      .make_input = R"(  {
    int d, i;
    for (d = 0; d < DIM; ++d) {
      float phase = 0.0f;
      for (i = 0; i < HDRL_POLICY_OBSERVATION_SIZE; ++i) phase += observation[i] * theta[i * DIM + d];
      phase += phase_offset[d];
      input[d] = cosf(phase);
      input[DIM + d] = sinf(phase);
    }
  }
)",
  };
}

}  // namespace hdrl::c_export

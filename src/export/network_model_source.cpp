// A DQN agent in C: every member's online network, and its prior network when it has one, as
// dense layers with ReLU between them.

#include <fmt/format.h>

#include <vector>

#include "c_arrays.hpp"
#include "hdrl/agents/agent_support.hpp"
#include "model_source.hpp"

namespace hdrl::c_export {
namespace {

// The networks in the order the C arrays hold them: the members' online networks, then their
// priors, one member's alone when options.member names one.
std::vector<const DenseNetwork*> exported_networks(const NetworkEnsemble& ensemble,
                                                   const CPolicyOptions& options) {
  const int members = static_cast<int>(ensemble.online.size());
  if (options.member) require_member(*options.member, members);
  std::vector<const DenseNetwork*> networks;
  for (const auto* group : {&ensemble.online, &ensemble.prior}) {
    if (group->empty()) continue;
    for (int i = 0; i < members; ++i) {
      if (!options.member || *options.member == i) {
        networks.push_back(&(*group)[static_cast<std::size_t>(i)]);
      }
    }
  }
  return networks;
}

}  // namespace

ModelSource network_model_source(const NetworkEnsemble& ensemble, const CPolicyOptions& options) {
  const std::vector<const DenseNetwork*> networks = exported_networks(ensemble, options);
  const DenseNetwork& shape = *networks.front();
  std::vector<int> inputs;
  std::vector<int> outputs;
  for (const DenseLayer& layer : shape) {
    inputs.push_back(layer.inputs);
    outputs.push_back(layer.outputs);
  }
  std::vector<std::span<const float>> rows;
  std::vector<float> biases;
  for (const DenseNetwork* network : networks) {
    for (const DenseLayer& layer : *network) {
      require_finite_values(layer.weight, "network");
      require_finite_values(layer.bias, "network");
      for (int o = 0; o < layer.outputs; ++o) {
        rows.emplace_back(&layer.weight[static_cast<std::size_t>(o * layer.inputs)],
                          static_cast<std::size_t>(layer.inputs));
      }
      biases.insert(biases.end(), layer.bias.begin(), layer.bias.end());
    }
  }
  std::size_t weight_count = 0;
  for (const auto row : rows) weight_count += row.size();
  const int members =
      static_cast<int>(ensemble.prior.empty() ? networks.size() : networks.size() / 2);
  return {
      .observation_size = shape.front().inputs,
      .action_count = shape.back().outputs,
      .members = members,
      .definitions = fmt::format(
          R"(#define LAYERS {layers}
#define WIDEST {widest}
#define ROWS_PER_NETWORK {rows_per_network}
#define WEIGHTS_PER_NETWORK {weights_per_network}
{prior_scale}
/* Every network has these layers: output o of a layer is bias[o] + row o . input, with ReLU
   between layers and none after the last. */
{inputs}{outputs}
/* The networks' weight rows, then their biases, network after network: the members' online
   networks, then their prior networks. */
{weights}{biases}
static void network_q(int network, const float *observation, float *q) {{
  float hidden[2][WIDEST];
  const float *x = observation;
  int row = network * ROWS_PER_NETWORK, w = network * WEIGHTS_PER_NETWORK, l, o, i;
  for (l = 0; l < LAYERS; ++l) {{
    float *y = l + 1 == LAYERS ? q : hidden[l % 2];
    for (o = 0; o < layer_outputs[l]; ++o, ++row) {{
      float sum = 0.0f;
      for (i = 0; i < layer_inputs[l]; ++i, ++w) sum += {term} * x[i];
      y[o] = biases[row] + {scaled};
      if (l + 1 < LAYERS && y[o] < 0.0f) y[o] = 0.0f;
    }}
    x = y;
  }}
}}

static void member_q(int member, const float *input, float *q) {{
  network_q(member, input, q);{add_prior}
}}
)",
          fmt::arg("layers", shape.size()), fmt::arg("widest", *std::ranges::max_element(outputs)),
          fmt::arg("rows_per_network", rows.size() / networks.size()),
          fmt::arg("weights_per_network", weight_count / networks.size()),
          fmt::arg("prior_scale",
                   ensemble.prior.empty()
                       ? std::string()
                       : fmt::format("#define PRIOR_SCALE {:#}f\n", ensemble.prior_scale)),
          fmt::arg("inputs", int_array("layer_inputs", inputs)),
          fmt::arg("outputs", int_array("layer_outputs", outputs)),
          fmt::arg("weights", weight_arrays(rows, options.precision)),
          fmt::arg("biases", float_array("biases", biases)),
          fmt::arg("term", weight_term("w", options.precision)),
          fmt::arg("scaled", scaled_sum("sum", "row", options.precision)),
          fmt::arg("add_prior", ensemble.prior.empty() ? std::string() : R"(
  {
    float prior[HDRL_POLICY_ACTION_COUNT];
    int a;
    network_q(MEMBERS + member, input, prior);
    for (a = 0; a < HDRL_POLICY_ACTION_COUNT; ++a) q[a] += PRIOR_SCALE * prior[a];
  })")),
      .input_length = {},
      .make_input = {},
  };
}

}  // namespace hdrl::c_export

#pragma once

// A DQN agent's Q-functions as plain arrays, for code that has no LibTorch (the C export): each
// member's Q(x) = online(x) + prior_scale * prior(x), every network a stack of dense layers
// with ReLU between them and none after the last.

#include <vector>

namespace hdrl {

struct DenseLayer {
  int inputs = 0;
  int outputs = 0;
  std::vector<float> weight;  // outputs x inputs, row-major: output o = bias[o] + row o . x
  std::vector<float> bias;    // outputs
};

using DenseNetwork = std::vector<DenseLayer>;

struct NetworkEnsemble {
  std::vector<DenseNetwork> online;  // one per member
  std::vector<DenseNetwork> prior;   // one per member, or none
  float prior_scale = 0.0F;
};

// What an agent made of networks offers beside the Agent interface. An interface of its own,
// so that the DQN agents can stay in the LibTorch plugin and still be reached through it.
class NetworkEnsembleSource {
 public:
  virtual NetworkEnsemble network_ensemble() const = 0;

 protected:
  ~NetworkEnsembleSource() = default;
};

}  // namespace hdrl

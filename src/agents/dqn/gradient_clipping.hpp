#pragma once

// Gradient clipping for k networks stacked in one tensor per layer, apart from the agent so that
// a test can check it on tensors of its own. The tensor type alone is declared here; callers
// bring LibTorch.

#include <ATen/core/Tensor.h>

#include <vector>

namespace hdrl {

// torch::nn::utils::clip_grad_norm_ applied to each network alone: network i's gradient, over
// every parameter's slice [i], is scaled by max_norm / (norm_i + 1e-6) where that is below 1.
// One network's long gradient must not shrink another's, as separate networks' would not.
//   parameters  tensors of shape [k, ...] whose grad() is defined
void clip_gradient_norm_of_each_network(const std::vector<at::Tensor>& parameters, double max_norm);

}  // namespace hdrl

#pragma once

// The first layer of k stacked networks on one-hot rows, apart from the agent so that a test can
// check it against the dense product. The tensor type alone is declared here; callers bring
// LibTorch.

#include <ATen/core/Tensor.h>

namespace hdrl {

// x W + b for B rows x of which each has at most one entry that is not zero, given as that
// entry's column c and value v (c = -1 where every entry is zero): row c of each network's W
// times v, plus b. B gathers of h values take the place of a B x n x h product, so that the cost
// follows the nonzeros and not n (a DeepSea-50 row has 2500 entries, one of them 1). The values
// are the dense product's, bit for bit where v is 1 or the row is zero, and the gradient of W
// lands on the gathered rows alone.
//   weights  [k, n, h]   biases [k, 1, h]
//   columns  [B] int64   values [B] float
//   returns  [k, B, h]
at::Tensor one_hot_layer(const at::Tensor& weights, const at::Tensor& biases,
                         const at::Tensor& columns, const at::Tensor& values);

}  // namespace hdrl

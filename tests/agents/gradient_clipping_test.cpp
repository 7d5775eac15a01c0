// Clipping the gradients of stacked networks, on gradients small enough to check by hand.

#include "gradient_clipping.hpp"

#include <ATen/ATen.h>
#include <gtest/gtest.h>

#include <vector>

namespace hdrl {
namespace {

// A parameter of k = 2 networks whose gradient is `gradient`, laid out [2, ...].
at::Tensor parameter_with_gradient(std::vector<float> gradient, at::IntArrayRef sizes) {
  at::Tensor parameter = at::zeros(sizes).requires_grad_(true);
  parameter.mutable_grad() = at::tensor(gradient).view(sizes);
  return parameter;
}

TEST(GradientClipping, ScalesEachNetworkDownToTheNormAloneAndLeavesAShortOneAlone) {
  // Network 0: gradient (3, 0 | 4) of norm 5; network 1: (0, 30 | 40) of norm 50. Two
  // parameters per network, a weight [2, 1, 2] and a bias [2, 1].
  const std::vector<at::Tensor> parameters{
      parameter_with_gradient({3, 0, /**/ 0, 30}, {2, 1, 2}),
      parameter_with_gradient({4, /**/ 40}, {2, 1}),
  };
  clip_gradient_norm_of_each_network(parameters, 10.0);
  const at::Tensor weight = parameters[0].grad();
  const at::Tensor bias = parameters[1].grad();
  // Network 0 is within the norm: untouched, bit for bit.
  EXPECT_EQ(weight[0][0][0].item<float>(), 3.0F);
  EXPECT_EQ(bias[0][0].item<float>(), 4.0F);
  // Network 1 is scaled by 10 / 50 over both of its parameters: (0, 6 | 8), of norm 10.
  EXPECT_NEAR(weight[1][0][0].item<float>(), 0.0F, 1e-6);
  EXPECT_NEAR(weight[1][0][1].item<float>(), 6.0F, 1e-5);
  EXPECT_NEAR(bias[1][0].item<float>(), 8.0F, 1e-5);
}

}  // namespace
}  // namespace hdrl

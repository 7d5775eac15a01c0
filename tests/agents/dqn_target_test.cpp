// The Double-DQN target on a case small enough to compute by hand.

#include <ATen/ATen.h>
#include <gtest/gtest.h>

#include <vector>

#include "double_dqn_target.hpp"

namespace hdrl {
namespace {

at::Tensor tensor_of(std::vector<float> values, at::IntArrayRef sizes) {
  return at::tensor(values).view(sizes);
}

TEST(DdqnTarget, LetsTheOnlineNetworkPickAndTheTargetNetworkValue) {
  // k = 2 networks, B = 2 transitions, m = 3 actions.
  const at::Tensor next_online = tensor_of({1, 5, 2, /**/ 3, 0, 1,   // network 0
                                            0, 0, 4, /**/ 2, 6, 1},  // network 1
                                           {2, 2, 3});
  const at::Tensor next_target = tensor_of({10, 20, 30, /**/ 7, 8, 9,  // network 0
                                            1, 2, 3, /**/ 4, 5, 6},    // network 1
                                           {2, 2, 3});
  const at::Tensor rewards = tensor_of({1, -1}, {2});
  const at::Tensor discounts = tensor_of({0.9F, 0}, {2});
  const at::Tensor targets = double_dqn_targets(next_online, next_target, rewards, discounts);
  ASSERT_EQ(targets.sizes(), (std::vector<std::int64_t>{2, 2}));
  // Network 0, transition 0: online argmax is action 1, valued 20 by the target network (a plain
  // DQN target would take the target's own maximum, 30): 1 + 0.9 * 20.
  EXPECT_FLOAT_EQ(targets[0][0].item<float>(), 19.0F);
  // Transition 1 ended in a terminal state: the reward alone.
  EXPECT_FLOAT_EQ(targets[0][1].item<float>(), -1.0F);
  // Network 1 picks with its own online values (action 2) and its own target: 1 + 0.9 * 3.
  EXPECT_FLOAT_EQ(targets[1][0].item<float>(), 3.7F);
  EXPECT_FLOAT_EQ(targets[1][1].item<float>(), -1.0F);
}

}  // namespace
}  // namespace hdrl

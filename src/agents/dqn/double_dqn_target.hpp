#pragma once

// The Double-DQN target (van Hasselt et al. 2016), apart from the agent so that a test can check
// it on tensors of its own. The tensor type alone is declared here; callers bring LibTorch.

#include <ATen/core/Tensor.h>

namespace hdrl {

// y = r + gamma * (1 - terminated) * Q_target(s', argmax_a Q_online(s', a)) for every network and
// transition: the online network picks the action at s', the target network values it.
//   next_online_q, next_target_q  [k, B, m]   Q-values of s' of the k networks
//   rewards, not_terminated       [B]          float, not_terminated in {0, 1}
//   returns                        [k, B]
at::Tensor double_dqn_targets(const at::Tensor& next_online_q, const at::Tensor& next_target_q,
                              const at::Tensor& rewards, const at::Tensor& not_terminated,
                              double gamma);

}  // namespace hdrl

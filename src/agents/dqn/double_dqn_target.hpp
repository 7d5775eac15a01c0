#pragma once

// The Double-DQN target (van Hasselt et al. 2016), apart from the agent so that a test can check
// it on tensors of its own. The tensor type alone is declared here; callers bring LibTorch.

#include <ATen/core/Tensor.h>

namespace hdrl {

// y = r + discount * Q_target(s', argmax_a Q_online(s', a)) for every network and transition:
// the online network picks the action at s', the target network values it. The replay buffer
// gives each transition its discount: gamma^n over a horizon of n steps, 0 where it terminated.
//   next_online_q, next_target_q  [k, B, m]   Q-values of s' of the k networks
//   rewards, discounts            [B]          float
//   returns                        [k, B]
at::Tensor double_dqn_targets(const at::Tensor& next_online_q, const at::Tensor& next_target_q,
                              const at::Tensor& rewards, const at::Tensor& discounts);

}  // namespace hdrl

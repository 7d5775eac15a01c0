#pragma once

// DDQN, TDQN and BDQN (docs/method.md §6) as one agent: k separate MLPs n -> 128 -> 256 -> m of one
// shape, trained together as stacked weights, and one replay buffer with bootstrap masks.
// DDQN is k = 1 with epsilon-greedy acting; TDQN re-draws the acting network every step, BDQN
// every episode, and both act greedily. prior_scale > 0 adds a fixed random prior network to
// each member (Osband et al. 2018). Every hyperparameter comes from the Config.
//
// Per environment step:
//   act      with probability epsilon a uniformly random action, otherwise the argmax of the
//            acting network's Q-values;
//   observe  store (s, a, r, s', terminated) with a Bernoulli(p) mask; every train_every steps,
//            once the buffer holds a minibatch, gradient_steps Adam steps on the masked Huber
//            loss against the Double-DQN target for all k networks at once, each network's
//            gradient clipped to max_grad_norm; copy the target networks every target_sync
//            steps or episodes.
//
// LibTorch stays behind the pointer to Networks: only the library's own source file sees it.

#include <cstdint>
#include <memory>
#include <vector>

#include "hdrl/agents/network_ensemble.hpp"
#include "hdrl/agents/off_policy_agent.hpp"
#include "hdrl/config.hpp"

namespace hdrl {

class DqnAgent final : public OffPolicyAgent, public NetworkEnsembleSource {
 public:
  // Throws hdrl::Error for an invalid config. Sets LibTorch's thread count to config.threads for
  // the whole process.
  DqnAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed);
  ~DqnAgent() override;
  DqnAgent(const DqnAgent&) = delete;
  DqnAgent& operator=(const DqnAgent&) = delete;

  // The trainable parameters of network `member` (weights, then bias, layer by layer).
  std::vector<float> member_parameters(int member) const;

  NetworkEnsemble network_ensemble() const override;

 private:
  struct Networks;

  void member_q_values(int member, std::span<const float> observation, std::span<float> q) override;
  void learn() override;
  void sync_target() override;
  // The networks and Adam's state, in LibTorch's own archive format.
  void save_model(ByteWriter& out) const override;
  void load_model(ByteReader& in) override;

  double max_grad_norm_;                // 0: no clipping
  std::unique_ptr<Networks> networks_;  // weight initialisation has a stream of its own
  Minibatch minibatch_;                 // scratch of learn
};

}  // namespace hdrl

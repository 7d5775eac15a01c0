#pragma once

// QHD, TQHD and BQHD as one agent: an ensemble of k HDC Q-models with fixed random priors,
// a shared phasor encoder and one replay buffer with bootstrap masks (spec sections 2-3).
// QHD is k = 1 with no prior, a zero model and epsilon-greedy acting; TQHD re-draws the acting
// sub-model every step, BQHD every episode. Every hyperparameter comes from the Config.
//
// Per environment step:
//   act      encode s once, Q of the acting sub-model, greedy (ties broken at random) or,
//            with probability epsilon, a uniformly random action;
//   observe  store (s, a, r, s', terminated) with a Bernoulli(p) mask; every train_every steps,
//            once the buffer holds a minibatch, sample B transitions, encode s and s' in one
//            batched call and apply Eq. 4 to all sub-models at once; copy the target every
//            target_sync steps or episodes.

#include <cstdint>

#include "hdrl/agent.hpp"
#include "hdrl/config.hpp"
#include "hdrl/hdc/phasor_encoder.hpp"
#include "hdrl/hdc/stacked_ensemble.hpp"
#include "hdrl/replay/replay_buffer.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

class HdcAgent final : public Agent {
 public:
  // Throws hdrl::Error for an invalid config or an obs_scale of the wrong length.
  HdcAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed);

  void on_episode_start() override;
  int act(std::span<const float> observation) override;
  void observe(const Transition& transition) override;
  void on_episode_end() override;

  double epsilon() const;
  int acting_member() const { return acting_member_; }
  long long steps() const { return steps_; }
  long long updates() const { return updates_; }
  const StackedEnsemble& ensemble() const { return ensemble_; }
  const PhasorEncoder& encoder() const { return encoder_; }
  const ReplayBuffer& replay() const { return replay_; }

 private:
  void train_once();
  void draw_acting_member();

  Config config_;
  int action_count_;
  Pcg64 init_rng_;    // encoder and model initialisation
  Pcg64 acting_rng_;  // sub-model choice, epsilon, ties
  Pcg64 replay_rng_;  // masks and minibatch sampling
  PhasorEncoder encoder_;
  StackedEnsemble ensemble_;
  ReplayBuffer replay_;
  int acting_member_ = 0;
  long long steps_ = 0;
  long long episodes_ = 0;
  long long updates_ = 0;
  // Scratch, kept across steps so that the hot path allocates nothing.
  RowMatrix act_features_;
  Minibatch minibatch_;
  RowMatrix batch_states_;    // 2B x n: the minibatch's s, then its s'
  RowMatrix batch_features_;  // 2B x 2D
};

}  // namespace hdrl

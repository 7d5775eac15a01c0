#pragma once

// QHD, TQHD and BQHD as one agent: an ensemble of k HDC Q-models with fixed random priors,
// a shared phasor encoder and one replay buffer with bootstrap masks (docs/method.md §3-4).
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
//
// The config's pre_encode, batch_encode, mask_draw and stacked switch off (or on) the paper's
// four edge optimisations one at a time (docs/method.md §5) to measure what each is worth.

#include <cstdint>
#include <span>
#include <vector>

#include "hdrl/agent.hpp"
#include "hdrl/config.hpp"
#include "hdrl/hdc/phasor_encoder.hpp"
#include "hdrl/hdc/stacked_ensemble.hpp"
#include "hdrl/replay/feature_store.hpp"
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
  // The latest single-state encoding, cached_features_, becomes that of `observation`; with
  // pre_encode it is reused when it already is.
  void encode_latest(std::span<const float> observation);
  void store_encodings(int slot, const Transition& transition);
  void encode_minibatch();
  void update_ensemble(const EncodedBatch& batch);

  Config config_;
  int action_count_;
  Pcg64 init_rng_;    // encoder and model initialisation
  Pcg64 acting_rng_;  // sub-model choice, epsilon, ties
  Pcg64 replay_rng_;  // masks and minibatch sampling
  PhasorEncoder encoder_;
  StackedEnsemble ensemble_;
  ReplayBuffer replay_;
  FeatureStore features_;  // pre_encode only; grows as the buffer fills
  int acting_member_ = 0;
  long long steps_ = 0;
  long long episodes_ = 0;
  long long updates_ = 0;
  // Scratch, kept across steps so that the hot path allocates nothing.
  std::vector<float> cached_observation_;  // pre_encode: what cached_features_ encodes
  RowMatrix cached_features_;              // 1 x 2D
  RowMatrix next_features_;                // 1 x 2D, pre_encode: an s' on its way to the cache
  RowMatrix row_features_;                 // 1 x 2D, batch_encode = false: one state's
  Minibatch minibatch_;
  RowMatrix batch_states_;    // 2B x n: the minibatch's s, then its s'
  RowMatrix batch_features_;  // 2B x 2D
};

}  // namespace hdrl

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
//            once the buffer holds a minibatch, gradient_steps times: sample B transitions,
//            encode s and s' in one batched call and apply Eq. 4 to all sub-models at once;
//            copy the target every target_sync steps or episodes.
//
// The config's pre_encode, batch_encode, mask_draw and stacked switch off (or on) the paper's
// four edge optimisations one at a time (docs/method.md §5) to measure what each is worth.

#include <cstdint>
#include <span>
#include <vector>

#include "hdrl/agents/off_policy_agent.hpp"
#include "hdrl/config.hpp"
#include "hdrl/hdc/phasor_encoder.hpp"
#include "hdrl/hdc/stacked_ensemble.hpp"
#include "hdrl/replay/feature_store.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {

class HdcAgent final : public OffPolicyAgent {
 public:
  // Throws hdrl::Error for an invalid config or an obs_scale of the wrong length.
  HdcAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed);

  const StackedEnsemble& ensemble() const { return ensemble_; }
  const PhasorEncoder& encoder() const { return encoder_; }

 private:
  void member_q_values(int member, std::span<const float> observation, std::span<float> q) override;
  void on_stored(int slot, const Transition& transition) override;
  void learn() override;
  void sync_target() override { ensemble_.sync_target(); }
  void save_model(ByteWriter& out) const override;
  void load_model(ByteReader& in) override;
  // The latest single-state encoding, cached_features_, becomes that of `observation`; with
  // pre_encode it is reused when it already is.
  void encode_latest(std::span<const float> observation);
  void encode_minibatch();
  void update_ensemble(const EncodedBatch& batch);

  HdcConfig config_;
  Pcg64 init_rng_;  // encoder and model initialisation
  PhasorEncoder encoder_;
  StackedEnsemble ensemble_;
  FeatureStore features_;  // pre_encode only; grows as the buffer fills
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

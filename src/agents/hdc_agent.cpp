#include "hdrl/agents/hdc_agent.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "hdrl/agents/agent_support.hpp"
#include "hdrl/error.hpp"

namespace hdrl {

HdcAgent::HdcAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed)
    : config_(validated(config)),
      action_count_(action_count),
      init_rng_(Pcg64::for_stream(seed, kInitStream)),
      acting_rng_(Pcg64::for_stream(seed, kActingStream)),
      replay_rng_(Pcg64::for_stream(seed, kReplayStream)),
      encoder_(observation_size, config.dim, config.bias_phase, config.obs_scale, init_rng_),
      ensemble_(config.ensemble_size, action_count, config.dim,
                config.model_init == "zero" ? ModelInit::zero : ModelInit::normal,
                config.prior_scale, init_rng_),
      replay_(config.replay_capacity, observation_size, config.ensemble_size, config.mask_prob,
              config.mask_draw == "episode" ? MaskDraw::per_episode : MaskDraw::per_transition),
      features_(config.replay_capacity, 2 * config.dim) {}

double HdcAgent::epsilon() const { return linear_epsilon(config_, steps_); }

void HdcAgent::draw_acting_member() {
  acting_member_ = static_cast<int>(acting_rng_.integers(0, config_.ensemble_size));
}

void HdcAgent::on_episode_start() {
  if (config_.resample == "episode") draw_acting_member();
  replay_.start_episode();
}

void HdcAgent::encode_latest(std::span<const float> observation) {
  if (config_.pre_encode && std::ranges::equal(observation, cached_observation_)) return;
  encoder_.encode(Eigen::Map<const RowMatrix>(observation.data(), 1, encoder_.input_size()),
                  cached_features_);
  if (config_.pre_encode) cached_observation_.assign(observation.begin(), observation.end());
}

int HdcAgent::act(std::span<const float> observation) {
  require_observation(observation, encoder_.input_size());
  if (config_.resample == "step") draw_acting_member();
  if (acting_rng_.uniform() < epsilon()) {
    return static_cast<int>(acting_rng_.integers(0, action_count_));
  }
  encode_latest(observation);
  const Vector q = ensemble_.member_q_values(acting_member_, cached_features_.row(0));
  // Ties are broken at random: a zero model (QHD at the start, or on a sparse task) would
  // otherwise always pick the first action and never see a reward.
  const float best = q.maxCoeff();
  int ties = 0;
  int choice = 0;
  for (int a = 0; a < action_count_; ++a) {
    if (q(a) == best && acting_rng_.integers(0, ++ties) == 0) choice = a;
  }
  return choice;
}

void HdcAgent::observe(const Transition& transition) {
  require_finite(transition.next_observation, "next observation");
  if (!std::isfinite(transition.reward)) {
    throw Error(fmt::format("reward is {} (rewards must be finite)", transition.reward));
  }
  const int slot = replay_.add(transition.observation, transition.action, transition.reward,
                               transition.next_observation, transition.terminated, replay_rng_);
  if (config_.pre_encode) store_encodings(slot, transition);
  ++steps_;
  if (replay_.size() >= config_.batch_size && steps_ % config_.train_every == 0) train_once();
  if (config_.target_sync_unit == "steps" && steps_ % config_.target_sync == 0) {
    ensemble_.sync_target();
  }
}

void HdcAgent::on_episode_end() {
  ++episodes_;
  if (config_.target_sync_unit == "episodes" && episodes_ % config_.target_sync == 0) {
    ensemble_.sync_target();
  }
}

void HdcAgent::store_encodings(int slot, const Transition& transition) {
  // s was encoded to act in it, or by the previous observe() as its s'; it is encoded here only
  // when neither happened (a random first action of an episode, or a caller that skips act()).
  encode_latest(transition.observation);
  const auto& next = transition.next_observation;
  encoder_.encode(Eigen::Map<const RowMatrix>(next.data(), 1, encoder_.input_size()),
                  next_features_);
  features_.put(slot, cached_features_.row(0), next_features_.row(0));
  // s' is the next act()'s observation (unless the episode ends here): act() reuses its encoding.
  cached_features_.swap(next_features_);
  cached_observation_.assign(next.begin(), next.end());
}

// batch_features_ becomes the minibatch's s features (top B rows), then its s' features.
void HdcAgent::encode_minibatch() {
  const int batch = config_.batch_size;
  if (config_.pre_encode) {
    features_.gather(minibatch_.slots, batch_features_);
    return;
  }
  if (config_.batch_encode) {
    // One batched encoding of s and s' together (the paper's "batching" optimisation).
    batch_states_.resize(2 * batch, encoder_.input_size());
    batch_states_.topRows(batch) = minibatch_.states;
    batch_states_.bottomRows(batch) = minibatch_.next_states;
    encoder_.encode(batch_states_, batch_features_);
    return;
  }
  batch_features_.resize(2 * batch, 2 * encoder_.dim());
  for (int b = 0; b < batch; ++b) {
    encoder_.encode(minibatch_.states.row(b), row_features_);
    batch_features_.row(b) = row_features_.row(0);
    encoder_.encode(minibatch_.next_states.row(b), row_features_);
    batch_features_.row(batch + b) = row_features_.row(0);
  }
}

void HdcAgent::update_ensemble(const EncodedBatch& batch) {
  const auto learning_rate = static_cast<float>(config_.learning_rate);
  const auto gamma = static_cast<float>(config_.gamma);
  if (config_.stacked) {
    ensemble_.td_update(batch, learning_rate, gamma);
    return;
  }
  for (int member = 0; member < config_.ensemble_size; ++member) {
    ensemble_.td_update_member(member, batch, learning_rate, gamma);
  }
}

void HdcAgent::train_once() {
  const int batch = config_.batch_size;
  replay_.sample(batch, replay_rng_, minibatch_);
  encode_minibatch();
  const EncodedBatch encoded{
      .features = batch_features_.topRows(batch),
      .next_features = batch_features_.bottomRows(batch),
      .actions = minibatch_.actions,
      .rewards = minibatch_.rewards,
      .terminated = minibatch_.terminated,
      .masks = replay_.masks_all_ones() ? nullptr : &minibatch_.masks,
  };
  update_ensemble(encoded);
  ++updates_;
}

}  // namespace hdrl

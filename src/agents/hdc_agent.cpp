#include "hdrl/agents/hdc_agent.hpp"

#include <algorithm>
#include <cmath>

#include "hdrl/agents/agent_support.hpp"

namespace hdrl {
namespace {

// The standard deviation of each prior element that gives prior_scale its unit (docs/method.md
// §4). Only the real half of a prior is drawn, so Q_P(s, a) = sum_d cos(phi_d) P_d / D; with the
// phases spread over the circle, cos(phi_d) has variance 1/2 over states, and Q_P's spread is
// sigma_e sqrt(D / 2) / D = sigma_e / sqrt(2D). A spread of prior_scale needs
// sigma_e = prior_scale sqrt(2D).
double prior_element_scale(const Config& config) {
  if (config.prior_unit == PriorUnit::element) return config.prior_scale;
  return config.prior_scale * std::sqrt(2.0 * config.dim);
}

}  // namespace

HdcAgent::HdcAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed)
    : OffPolicyAgent(config, observation_size, action_count, seed, config.mask_draw,
                     TieBreak::at_random),
      config_(config),
      init_rng_(Pcg64::for_stream(seed, kInitStream)),
      encoder_(observation_size, config.dim, config.bias_phase, config.obs_scale, init_rng_),
      ensemble_(config.ensemble_size, action_count, config.dim, config.model_init,
                prior_element_scale(config), init_rng_),
      features_(config.replay_capacity, 2 * config.dim) {
  if (config.bf16_products) ensemble_.use_bf16_products();
}

void HdcAgent::encode_latest(std::span<const float> observation) {
  if (config_.pre_encode && std::ranges::equal(observation, cached_observation_)) return;
  encoder_.encode(Eigen::Map<const RowMatrix>(observation.data(), 1, encoder_.input_size()),
                  cached_features_);
  if (config_.pre_encode) cached_observation_.assign(observation.begin(), observation.end());
}

void HdcAgent::member_q_values(int member, std::span<const float> observation, std::span<float> q) {
  encode_latest(observation);
  ensemble_.member_q_values(member, cached_features_.row(0), q);
}

void HdcAgent::on_stored(int slot, const Transition& transition) {
  if (!config_.pre_encode) return;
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
  const int batch = common().batch_size;
  if (config_.pre_encode) {
    features_.gather(minibatch_.slots, minibatch_.last_slots, batch_features_);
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
  const auto step_size = static_cast<float>(learning_rate());
  if (config_.stacked) {
    ensemble_.td_update(batch, step_size);
    return;
  }
  for (int member = 0; member < common().ensemble_size; ++member) {
    ensemble_.td_update_member(member, batch, step_size);
  }
}

void HdcAgent::learn() {
  const int batch = common().batch_size;
  sample_minibatch(minibatch_);
  encode_minibatch();
  const EncodedBatch encoded{
      .features = batch_features_.topRows(batch),
      .next_features = batch_features_.bottomRows(batch),
      .actions = minibatch_.actions,
      .rewards = minibatch_.rewards,
      .discounts = minibatch_.discounts,
      .masks = replay().masks_all_ones() ? nullptr : &minibatch_.masks,
  };
  update_ensemble(encoded);
}

void HdcAgent::save_model(ByteWriter& out) const {
  init_rng_.save(out);
  encoder_.save(out);
  ensemble_.save(out);
  features_.save(out);
}

void HdcAgent::load_model(ByteReader& in) {
  init_rng_ = Pcg64::load(in);
  encoder_.load(in);
  ensemble_.load(in);
  features_.load(in);
}

}  // namespace hdrl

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
      replay_(config.replay_capacity, observation_size, config.ensemble_size, config.mask_prob) {}

double HdcAgent::epsilon() const { return linear_epsilon(config_, steps_); }

void HdcAgent::draw_acting_member() {
  acting_member_ = static_cast<int>(acting_rng_.integers(0, config_.ensemble_size));
}

void HdcAgent::on_episode_start() {
  if (config_.resample == "episode") draw_acting_member();
}

int HdcAgent::act(std::span<const float> observation) {
  require_observation(observation, encoder_.input_size());
  if (config_.resample == "step") draw_acting_member();
  if (acting_rng_.uniform() < epsilon()) {
    return static_cast<int>(acting_rng_.integers(0, action_count_));
  }
  encoder_.encode(Eigen::Map<const RowMatrix>(observation.data(), 1, encoder_.input_size()),
                  act_features_);
  const Vector q = ensemble_.member_q_values(acting_member_, act_features_.row(0));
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
  replay_.add(transition.observation, transition.action, transition.reward,
              transition.next_observation, transition.terminated, replay_rng_);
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

void HdcAgent::train_once() {
  const int batch = config_.batch_size;
  replay_.sample(batch, replay_rng_, minibatch_);
  // One batched encoding of s and s' together (the paper's "batching" optimisation).
  batch_states_.resize(2 * batch, encoder_.input_size());
  batch_states_.topRows(batch) = minibatch_.states;
  batch_states_.bottomRows(batch) = minibatch_.next_states;
  encoder_.encode(batch_states_, batch_features_);
  const EncodedBatch encoded{
      .features = batch_features_.topRows(batch),
      .next_features = batch_features_.bottomRows(batch),
      .actions = minibatch_.actions,
      .rewards = minibatch_.rewards,
      .terminated = minibatch_.terminated,
      .masks = replay_.masks_all_ones() ? nullptr : &minibatch_.masks,
  };
  ensemble_.td_update(encoded, static_cast<float>(config_.learning_rate),
                      static_cast<float>(config_.gamma));
  ++updates_;
}

}  // namespace hdrl

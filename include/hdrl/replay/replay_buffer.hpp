#pragma once

// Experience replay with bootstrap masks (docs/method.md §4). It stores raw observations, never
// hypervectors, and what a transition needs and no more: a 16-bit action, one bit per mask
// entry, each observation once where it can, and a one-hot observation as its one entry
// (ObservationRows), so memory stays small (FeatureStore keeps hypervectors beside it when asked
// to). Within an episode a transition's s' is the next one's s,
// so an s' is kept apart only where the next transition starts elsewhere (an episode's end):
// the buffer sees that by comparing the two bit for bit, and sampling returns what was added.
// By default every stored transition gets its own Bernoulli(p) mask over the k sub-models, drawn
// once when it is stored; MaskDraw::per_episode gives all transitions of an episode one mask.

#include <cstdint>
#include <span>
#include <vector>

#include "hdrl/choices.hpp"
#include "hdrl/hdc/types.hpp"
#include "hdrl/replay/observation_rows.hpp"
#include "hdrl/rng.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {

// How sample() forms a sample's TD target from the transitions stored after it: the rewards of
// up to `steps` transitions of the same episode, discounted by gamma, then a bootstrap from the
// state they reach. One step is the one-step target of Eq. 4.
struct ReturnHorizon {
  int steps;
  float gamma;
};

// Sample b starts at slot slots[b] with states.row(b) and actions[b]; its target is
// rewards[b] + discounts[b] * max_a Q(next_states.row(b), a).
struct Minibatch {
  RowMatrix states;       // B x n
  RowMatrix next_states;  // B x n: the state the sample's horizon reaches
  std::vector<int> actions;
  std::vector<float> rewards;    // B: r_t + gamma r_{t+1} + ... over the horizon
  std::vector<float> discounts;  // B: gamma^(steps taken), 0 where the episode terminated
  RowMatrix masks;               // B x k in {0, 1}, the first transition's
  std::vector<int> slots;        // B: where each sample is stored, as add() returned it
  std::vector<int> last_slots;   // B: the slot whose s' is next_states.row(b)
};

class ReplayBuffer {
 public:
  ReplayBuffer(int capacity, int observation_size, int members, double mask_prob,
               MaskDraw mask_draw = MaskDraw::per_transition);

  // The largest action add() takes: actions are stored in 16 bits.
  static constexpr int kMaxAction = UINT16_MAX;

  // Returns the slot the transition went to; a full buffer overwrites its oldest transition.
  // Throws hdrl::Error for observations of another size or an action outside [0, kMaxAction].
  // mask_rng is used only when mask_prob < 1 (per episode: at the episode's first add()).
  int add(std::span<const float> state, int action, double reward,
          std::span<const float> next_state, bool terminated, Pcg64& mask_rng);
  // The next add() starts a new episode: with MaskDraw::per_episode it draws a new mask, and no
  // sample's horizon reaches across to it.
  void start_episode() {
    episode_mask_drawn_ = false;
    episode_starting_ = true;
  }
  // Uniform with replacement, the samples grouped by action (a minibatch is a multiset, and
  // grouped samples let the update run one matrix product per action). A sample's horizon ends
  // early where its episode ends (terminated, or its next transition starts an episode) or at
  // the newest transition.
  void sample(int batch_size, ReturnHorizon horizon, Pcg64& rng, Minibatch& out) const;

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  bool masks_all_ones() const { return mask_prob_ >= 1.0; }
  // Every observation stored so far was one-hot (ObservationRows), as DeepSea's are. The newest
  // transition's s' is not stored yet, so a minibatch may still hold a row that is not.
  bool observations_one_hot() const { return !states_.dense() && !next_states_apart_.dense(); }
  // Transition i's mask (0 <= i < size(), in storage order), for inspection.
  std::vector<std::uint8_t> mask(int i) const;
  // The bytes that the observations' storage holds.
  std::size_t observation_bytes() const;

  // The stored transitions, their masks and where the next one goes. load() requires the
  // capacity, observation size and member count this buffer was made with, and reads the
  // layout of the reader's format version.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  void draw_mask(Pcg64& mask_rng, std::size_t slot);
  std::size_t mask_bit_index(std::size_t slot, int member) const {
    return slot * static_cast<std::size_t>(members_) + static_cast<std::size_t>(member);
  }
  bool mask_bit(std::size_t slot, int member) const {
    return mask_bits_[mask_bit_index(slot, member)];
  }
  void set_mask_bit(std::size_t slot, int member, bool value) {
    mask_bits_[mask_bit_index(slot, member)] = value;
  }
  int newest_slot() const { return (next_ - 1 + capacity_) % capacity_; }
  // Whether the transition after `slot`, in storage order, is the next step of its episode.
  bool continues_episode(int slot) const;
  // Fills sample `row` of `out` with the transitions from `slot` on, over `horizon`.
  void gather_return(int slot, ReturnHorizon horizon, int row, Minibatch& out) const;
  // The newest transition's s', kept aside until the next add() shows whether it is that
  // transition's s; if not, it goes to next_states_apart_.
  void settle_newest_next_state(std::span<const float> next_transitions_state);
  // Slot's s' is stored apart unless it is, bit for bit, the following slot's s.
  void keep_next_state(int slot, std::span<const float> next_state,
                       std::span<const float> following_state);
  std::span<const float> pending_next_state() const {
    return {pending_next_state_.data(), static_cast<std::size_t>(observation_size_)};
  }
  // Where a slot's s' is kept, unless it is the newest's, kept aside: a row of one of the stores.
  struct StoredRow {
    const ObservationRows& store;
    int row;
  };
  StoredRow stored_next_state(int slot) const;
  void copy_next_state(int slot, Eigen::Ref<Eigen::RowVectorXf> out) const;

  int capacity_;
  int observation_size_;
  int members_;
  double mask_prob_;
  MaskDraw mask_draw_;
  int next_ = 0;
  int size_ = 0;
  ObservationRows states_;
  // Row `slot` holds that slot's s' when next_state_apart_[slot]. Its pages are touched only
  // where an episode ends, so a task of long episodes pays little for it.
  ObservationRows next_states_apart_;
  std::vector<bool> next_state_apart_;
  Eigen::RowVectorXf pending_next_state_;  // the newest transition's next state
  std::vector<std::uint16_t> actions_;
  std::vector<float> rewards_;
  std::vector<std::uint8_t> terminated_;
  // Slot holds its episode's first transition, as start_episode() marks it. A buffer filled
  // without start_episode() sees its episodes' ends from their s' alone (next_state_apart_).
  std::vector<bool> episode_starts_;
  bool episode_starting_ = true;
  std::vector<bool> mask_bits_;             // capacity x k, slot-major
  std::vector<std::uint8_t> episode_mask_;  // k, MaskDraw::per_episode's current mask
  bool episode_mask_drawn_ = false;
  mutable std::vector<int> sampled_;  // scratch of sample()
};

}  // namespace hdrl

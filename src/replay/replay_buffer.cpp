#include "hdrl/replay/replay_buffer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <optional>
#include <string_view>
#include <vector>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

// Checked before the storage is sized by them, which a negative size would make fail in the
// allocator instead.
int checked_capacity(int capacity, int observation_size, int members) {
  if (capacity <= 0 || observation_size <= 0 || members <= 0) {
    throw Error(
        fmt::format("replay buffer needs positive sizes, got capacity {}, observation {}, "
                    "members {}",
                    capacity, observation_size, members));
  }
  return capacity;
}

// Bit for bit, so that -0 and 0 differ and a NaN equals itself: the s' that sampling returns is
// exactly the one added.
bool same_bits(std::span<const float> left, std::span<const float> right) {
  return std::equal(left.begin(), left.end(), right.begin(), [](float a, float b) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
  });
}

// `rows` observations, one-hot ones as their entries (format 2), the others as all their values.
// entry_of(row) and value_at(row, column) give them.
template <class EntryOf, class ValueAt>
void put_observations(ByteWriter& out, std::size_t rows, int width, bool one_hot, EntryOf entry_of,
                      ValueAt value_at) {
  const auto row_of = [](std::size_t row) { return static_cast<int>(row); };
  out.put_bool(one_hot);
  if (one_hot) {
    out.put_array_of<std::int32_t>(rows,
                                   [&](std::size_t row) { return entry_of(row_of(row)).column; });
    out.put_array_of<float>(rows, [&](std::size_t row) { return entry_of(row_of(row)).value; });
    return;
  }
  const auto w = static_cast<std::size_t>(width);
  out.put_array_of<float>(
      rows * w, [&](std::size_t i) { return value_at(row_of(i / w), static_cast<int>(i % w)); });
}

// What put_observations wrote (format 1: all values, with no flag in front), each row handed to
// on_row(row, values) in turn; returns whether they were written as one-hot entries.
template <class OnRow>
bool get_observations(ByteReader& in, std::size_t rows, int width, std::string_view field,
                      OnRow on_row) {
  const bool one_hot = in.format_version() >= 2 && in.get_bool(field);
  const auto w = static_cast<std::size_t>(width);
  Eigen::RowVectorXf read = Eigen::RowVectorXf::Zero(width);
  const std::span<const float> values(read.data(), w);
  if (!one_hot) {
    in.get_array_of<float>(rows * w, field, [&](std::size_t i, float value) {
      read(static_cast<Eigen::Index>(i % w)) = value;
      if (i % w == w - 1) on_row(i / w, values);
    });
    return false;
  }
  std::vector<std::int32_t> columns(rows);
  in.get_array_into(std::span<std::int32_t>(columns), field);
  in.get_array_of<float>(rows, field, [&](std::size_t row, float value) {
    const std::int32_t column = columns[row];
    if (column < -1 || column >= width) {
      in.fail(fmt::format("{}: a one-hot entry's column is {}, outside -1 to {}", field, column,
                          width - 1));
    }
    if (column >= 0) read(column) = value;
    on_row(row, values);
    if (column >= 0) read(column) = 0.0F;
  });
  return true;
}

}  // namespace

ReplayBuffer::ReplayBuffer(int capacity, int observation_size, int members, double mask_prob,
                           MaskDraw mask_draw)
    : capacity_(checked_capacity(capacity, observation_size, members)),
      observation_size_(observation_size),
      members_(members),
      mask_prob_(mask_prob),
      mask_draw_(mask_draw),
      states_(capacity, observation_size),
      next_states_apart_(capacity, observation_size),
      next_state_apart_(static_cast<std::size_t>(capacity)),
      pending_next_state_(observation_size),
      actions_(static_cast<std::size_t>(capacity)),
      rewards_(static_cast<std::size_t>(capacity)),
      terminated_(static_cast<std::size_t>(capacity)),
      episode_starts_(static_cast<std::size_t>(capacity)),
      mask_bits_(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(members), true),
      episode_mask_(static_cast<std::size_t>(members), 1) {}

int ReplayBuffer::add(std::span<const float> state, int action, double reward,
                      std::span<const float> next_state, bool terminated, Pcg64& mask_rng) {
  if (state.size() != static_cast<std::size_t>(observation_size_) ||
      next_state.size() != static_cast<std::size_t>(observation_size_)) {
    throw Error(fmt::format("replay buffer stores observations of size {}, got {} and {}",
                            observation_size_, state.size(), next_state.size()));
  }
  if (action < 0 || action > kMaxAction) {
    throw Error(fmt::format("replay buffer stores actions 0 to {}, got {}", kMaxAction, action));
  }
  settle_newest_next_state(state);
  const auto slot = static_cast<std::size_t>(next_);
  states_.set(next_, state);
  pending_next_state_ = Eigen::Map<const Eigen::RowVectorXf>(next_state.data(), observation_size_);
  actions_[slot] = static_cast<std::uint16_t>(action);
  rewards_[slot] = static_cast<float>(reward);
  terminated_[slot] = terminated ? 1 : 0;
  episode_starts_[slot] = episode_starting_;
  episode_starting_ = false;
  if (!masks_all_ones()) draw_mask(mask_rng, slot);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  return static_cast<int>(slot);
}

void ReplayBuffer::settle_newest_next_state(std::span<const float> next_transitions_state) {
  if (size_ == 0) return;
  keep_next_state(newest_slot(), pending_next_state(), next_transitions_state);
}

void ReplayBuffer::keep_next_state(int slot, std::span<const float> next_state,
                                   std::span<const float> following_state) {
  const bool apart = !same_bits(following_state, next_state);
  next_state_apart_[static_cast<std::size_t>(slot)] = apart;
  if (apart) next_states_apart_.set(slot, next_state);
}

ReplayBuffer::StoredRow ReplayBuffer::stored_next_state(int slot) const {
  if (next_state_apart_[static_cast<std::size_t>(slot)]) return {next_states_apart_, slot};
  return {states_, (slot + 1) % capacity_};
}

void ReplayBuffer::copy_next_state(int slot, Eigen::Ref<Eigen::RowVectorXf> out) const {
  if (slot == newest_slot()) {
    out = pending_next_state_;
    return;
  }
  const auto [store, row] = stored_next_state(slot);
  store.copy_row(row, out);
}

std::size_t ReplayBuffer::observation_bytes() const {
  return states_.bytes() + next_states_apart_.bytes();
}

void ReplayBuffer::draw_mask(Pcg64& mask_rng, std::size_t slot) {
  if (mask_draw_ == MaskDraw::per_transition) {
    for (int i = 0; i < members_; ++i) set_mask_bit(slot, i, mask_rng.bernoulli(mask_prob_));
    return;
  }
  // Drawn at the first add() of an episode rather than in start_episode(), so that a buffer
  // filled without start_episode() still has a mask, and so that no draw is wasted on an
  // episode that stores nothing.
  if (!episode_mask_drawn_) {
    for (auto& bit : episode_mask_) bit = mask_rng.bernoulli(mask_prob_) ? 1 : 0;
    episode_mask_drawn_ = true;
  }
  for (int i = 0; i < members_; ++i) {
    set_mask_bit(slot, i, episode_mask_[static_cast<std::size_t>(i)] != 0);
  }
}

void ReplayBuffer::sample(int batch_size, ReturnHorizon horizon, Pcg64& rng, Minibatch& out) const {
  if (size_ == 0) throw Error("cannot sample from an empty replay buffer");
  if (batch_size <= 0)
    throw Error(fmt::format("a minibatch needs a positive size, got {}", batch_size));
  const auto count = static_cast<std::size_t>(batch_size);
  out.states.resize(batch_size, observation_size_);
  out.next_states.resize(batch_size, observation_size_);
  out.actions.resize(count);
  out.rewards.resize(count);
  out.discounts.resize(count);
  out.last_slots.resize(count);
  out.masks.resize(batch_size, members_);
  sampled_.resize(count);
  for (auto& index : sampled_) index = static_cast<int>(rng.integers(0, size_));
  // Grouped by action, each group in the order drawn: an insertion sort, which is stable like
  // std::stable_sort and gives its order, but needs no buffer (a training step allocates
  // nothing), and a minibatch is a few dozen slots.
  const auto by_action = [this](int left, int right) {
    return actions_[static_cast<std::size_t>(left)] < actions_[static_cast<std::size_t>(right)];
  };
  for (auto next = sampled_.begin(); next != sampled_.end(); ++next) {
    std::rotate(std::upper_bound(sampled_.begin(), next, *next, by_action), next, next + 1);
  }
  out.slots.assign(sampled_.begin(), sampled_.end());
  for (int b = 0; b < batch_size; ++b) {
    const int index = sampled_[static_cast<std::size_t>(b)];
    const auto slot = static_cast<std::size_t>(index);
    states_.copy_row(index, out.states.row(b));
    out.actions[static_cast<std::size_t>(b)] = actions_[slot];
    gather_return(index, horizon, b, out);
    for (int i = 0; i < members_; ++i) out.masks(b, i) = mask_bit(slot, i) ? 1.0F : 0.0F;
  }
}

bool ReplayBuffer::continues_episode(int slot) const {
  if (slot == newest_slot()) return false;
  const auto following = static_cast<std::size_t>((slot + 1) % capacity_);
  return !next_state_apart_[static_cast<std::size_t>(slot)] && !episode_starts_[following];
}

void ReplayBuffer::gather_return(int slot, ReturnHorizon horizon, int row, Minibatch& out) const {
  float sum = 0.0F;
  float discount = 1.0F;
  for (int step = 1;; ++step) {
    const auto at = static_cast<std::size_t>(slot);
    sum += discount * rewards_[at];
    if (terminated_[at] != 0) {
      discount = 0.0F;  // nothing to bootstrap from
      break;
    }
    discount *= horizon.gamma;
    if (step == horizon.steps || !continues_episode(slot)) break;
    slot = (slot + 1) % capacity_;
  }
  copy_next_state(slot, out.next_states.row(row));
  out.last_slots[static_cast<std::size_t>(row)] = slot;
  out.rewards[static_cast<std::size_t>(row)] = sum;
  out.discounts[static_cast<std::size_t>(row)] = discount;
}

std::vector<std::uint8_t> ReplayBuffer::mask(int i) const {
  std::vector<std::uint8_t> bits(static_cast<std::size_t>(members_));
  for (int member = 0; member < members_; ++member) {
    bits[static_cast<std::size_t>(member)] = mask_bit(static_cast<std::size_t>(i), member) ? 1 : 0;
  }
  return bits;
}

void ReplayBuffer::save(ByteWriter& out) const {
  out.put(capacity_);
  out.put(observation_size_);
  out.put(members_);
  out.put(next_);
  out.put(size_);
  const auto stored = static_cast<std::size_t>(size_);
  put_observations(
      out, stored, observation_size_, !states_.dense(),
      [this](int row) { return states_.entry(row); },
      [this](int row, int column) { return states_.at(row, column); });
  // Every s' is one-hot where both stores are and the newest, kept aside, is too.
  const std::optional<OneHotEntry> newest_entry = one_hot_entry(pending_next_state());
  const int newest = newest_slot();
  out.put_bool(next_states_apart_.dense());
  put_observations(
      out, stored, observation_size_,
      !states_.dense() && !next_states_apart_.dense() && newest_entry.has_value(),
      [&](int slot) {
        if (slot == newest) return *newest_entry;
        const auto [store, row] = stored_next_state(slot);
        return store.entry(row);
      },
      [&](int slot, int column) {
        if (slot == newest) return pending_next_state_(column);
        const auto [store, row] = stored_next_state(slot);
        return store.at(row, column);
      });
  // Actions as int and masks a byte per bit, as the format has them since before the buffer
  // stored them narrower.
  out.put_array_of<int>(stored, [this](std::size_t i) { return int{actions_[i]}; });
  out.put_array(std::span<const float>(rewards_).first(stored));
  out.put_array(std::span<const std::uint8_t>(terminated_).first(stored));
  const auto members = static_cast<std::size_t>(members_);
  out.put_array_of<std::uint8_t>(stored * members, [this, members](std::size_t bit) {
    return static_cast<std::uint8_t>(mask_bit(bit / members, static_cast<int>(bit % members)));
  });
  out.put_array(std::span<const std::uint8_t>(episode_mask_));
  out.put_bool(episode_mask_drawn_);
  out.put_array_of<std::uint8_t>(
      stored, [this](std::size_t i) { return std::uint8_t{episode_starts_[i]}; });
  out.put_bool(episode_starting_);
}

void ReplayBuffer::load(ByteReader& in) {
  in.expect(capacity_, "replay capacity");
  in.expect(observation_size_, "replay observation size");
  in.expect(members_, "replay member count");
  const auto next = in.get<int>("replay position");
  const auto size = in.get<int>("replay size");
  if (size < 0 || size > capacity_ || next < 0 || next >= capacity_ ||
      (size < capacity_ && next != size)) {
    in.fail(fmt::format("replay position {} and size {} do not fit a buffer of {}", next, size,
                        capacity_));
  }
  next_ = next;
  size_ = size;
  const auto stored = static_cast<std::size_t>(size);
  const bool has_layouts = in.format_version() >= 2;
  const bool states_one_hot =
      get_observations(in, stored, observation_size_, "replay states",
                       [this](std::size_t row, std::span<const float> values) {
                         states_.set(static_cast<int>(row), values);
                       });
  // As saved: rows that happen to be one-hot in a store that was dense leave it dense.
  if (has_layouts && !states_one_hot) states_.make_dense();
  // Each s' kept as add() keeps it: the newest's aside, the others apart unless they are the
  // next slot's s. The states are in already.
  const int newest = newest_slot();
  Eigen::RowVectorXf following(observation_size_);
  const std::span<const float> following_values(following.data(), following.size());
  if (has_layouts && in.get_bool("replay layout of next states apart")) {
    next_states_apart_.make_dense();
  }
  get_observations(in, stored, observation_size_, "replay next states",
                   [&](std::size_t row, std::span<const float> values) {
                     const int slot = static_cast<int>(row);
                     if (slot == newest) {
                       pending_next_state_ =
                           Eigen::Map<const Eigen::RowVectorXf>(values.data(), observation_size_);
                       return;
                     }
                     states_.copy_row((slot + 1) % capacity_, following);
                     keep_next_state(slot, values, following_values);
                   });
  in.get_array_of<int>(stored, "replay actions", [this, &in](std::size_t i, int action) {
    if (action < 0 || action > kMaxAction) {
      in.fail(fmt::format("a replay action is {}, outside 0 to {}", action, kMaxAction));
    }
    actions_[i] = static_cast<std::uint16_t>(action);
  });
  in.get_array_into(std::span<float>(rewards_).first(stored), "replay rewards");
  in.get_array_into(std::span<std::uint8_t>(terminated_).first(stored), "replay terminal flags");
  const auto members = static_cast<std::size_t>(members_);
  in.get_array_of<std::uint8_t>(
      stored * members, "replay masks", [this, &in, members](std::size_t bit, std::uint8_t value) {
        if (value > 1) in.fail("a replay mask bit is neither 0 nor 1");
        set_mask_bit(bit / members, static_cast<int>(bit % members), value == 1);
      });
  in.get_array_into(std::span<std::uint8_t>(episode_mask_), "replay episode mask");
  episode_mask_drawn_ = in.get_bool("replay episode mask flag");
  // Format 3 keeps where each episode starts; before it, the ends that the next states show are
  // all there is (one-step targets never needed more).
  std::fill(episode_starts_.begin(), episode_starts_.end(), false);
  if (in.format_version() >= 3) {
    in.get_array_of<std::uint8_t>(stored, "replay episode starts",
                                  [this, &in](std::size_t i, std::uint8_t value) {
                                    if (value > 1)
                                      in.fail("a replay episode start is neither 0 nor 1");
                                    episode_starts_[i] = value == 1;
                                  });
    episode_starting_ = in.get_bool("replay episode starting flag");
  }
  for (const auto& flags : {std::span<const std::uint8_t>(terminated_).first(stored),
                            std::span<const std::uint8_t>(episode_mask_)}) {
    if (std::any_of(flags.begin(), flags.end(), [](std::uint8_t bit) { return bit > 1; })) {
      in.fail("a replay flag or mask bit is neither 0 nor 1");
    }
  }
}

}  // namespace hdrl

#include "hdrl/replay/replay_buffer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>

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
bool same_bits(std::span<const float> left, const Eigen::Ref<const Eigen::RowVectorXf>& right) {
  return std::equal(left.begin(), left.end(), right.data(), [](float a, float b) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
  });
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
  if (!masks_all_ones()) draw_mask(mask_rng, slot);
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  return static_cast<int>(slot);
}

void ReplayBuffer::settle_newest_next_state(std::span<const float> next_transitions_state) {
  if (size_ == 0) return;
  keep_next_state(newest_slot(), pending_next_state_, next_transitions_state);
}

void ReplayBuffer::keep_next_state(int slot, const Eigen::RowVectorXf& next_state,
                                   std::span<const float> following_state) {
  const bool apart = !same_bits(following_state, next_state);
  next_state_apart_[static_cast<std::size_t>(slot)] = apart;
  if (apart) {
    next_states_apart_.set(
        slot,
        std::span<const float>(next_state.data(), static_cast<std::size_t>(next_state.size())));
  }
}

void ReplayBuffer::copy_next_state(int slot, Eigen::Ref<Eigen::RowVectorXf> out) const {
  if (slot == newest_slot()) {
    out = pending_next_state_;
  } else if (next_state_apart_[static_cast<std::size_t>(slot)]) {
    next_states_apart_.copy_row(slot, out);
  } else {
    states_.copy_row((slot + 1) % capacity_, out);
  }
}

float ReplayBuffer::next_state_at(int slot, int column) const {
  if (slot == newest_slot()) return pending_next_state_(column);
  if (next_state_apart_[static_cast<std::size_t>(slot)]) return next_states_apart_.at(slot, column);
  return states_.at((slot + 1) % capacity_, column);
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

void ReplayBuffer::sample(int batch_size, Pcg64& rng, Minibatch& out) const {
  if (size_ == 0) throw Error("cannot sample from an empty replay buffer");
  if (batch_size <= 0)
    throw Error(fmt::format("a minibatch needs a positive size, got {}", batch_size));
  const auto count = static_cast<std::size_t>(batch_size);
  out.states.resize(batch_size, observation_size_);
  out.next_states.resize(batch_size, observation_size_);
  out.actions.resize(count);
  out.rewards.resize(count);
  out.terminated.resize(count);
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
    const auto row = static_cast<std::size_t>(b);
    states_.copy_row(index, out.states.row(b));
    copy_next_state(index, out.next_states.row(b));
    out.actions[row] = actions_[slot];
    out.rewards[row] = rewards_[slot];
    out.terminated[row] = terminated_[slot];
    for (int i = 0; i < members_; ++i) out.masks(b, i) = mask_bit(slot, i) ? 1.0F : 0.0F;
  }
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
  const auto values = stored * static_cast<std::size_t>(observation_size_);
  const auto width = static_cast<std::size_t>(observation_size_);
  out.put_array_of<float>(values, [this, width](std::size_t i) {
    return states_.at(static_cast<int>(i / width), static_cast<int>(i % width));
  });
  out.put_array_of<float>(values, [this, width](std::size_t i) {
    return next_state_at(static_cast<int>(i / width), static_cast<int>(i % width));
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
  const auto values = stored * static_cast<std::size_t>(observation_size_);
  const auto width = static_cast<std::size_t>(observation_size_);
  Eigen::RowVectorXf read(observation_size_);
  in.get_array_of<float>(values, "replay states", [&](std::size_t i, float value) {
    read(static_cast<Eigen::Index>(i % width)) = value;
    if (i % width == width - 1) {
      states_.set(static_cast<int>(i / width), std::span<const float>(read.data(), width));
    }
  });
  // Each s' kept as add() keeps it: the newest's aside, the others apart unless they are the
  // next slot's s. The states are in already.
  const int newest = newest_slot();
  Eigen::RowVectorXf following(observation_size_);
  in.get_array_of<float>(values, "replay next states", [&](std::size_t i, float value) {
    read(static_cast<Eigen::Index>(i % width)) = value;
    if (i % width != width - 1) return;
    const int slot = static_cast<int>(i / width);
    if (slot == newest) {
      pending_next_state_ = read;
      return;
    }
    states_.copy_row((slot + 1) % capacity_, following);
    keep_next_state(slot, read, std::span<const float>(following.data(), width));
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
  for (const auto& flags : {std::span<const std::uint8_t>(terminated_).first(stored),
                            std::span<const std::uint8_t>(episode_mask_)}) {
    if (std::any_of(flags.begin(), flags.end(), [](std::uint8_t bit) { return bit > 1; })) {
      in.fail("a replay flag or mask bit is neither 0 nor 1");
    }
  }
}

}  // namespace hdrl

#include "hdrl/replay/replay_buffer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using Mask = std::vector<std::uint8_t>;

constexpr int kObservationSize = 2;

// Transition number i, told apart from every other by each of its fields.
struct Numbered {
  explicit Numbered(int i)
      : state{static_cast<float>(i), -static_cast<float>(i)},
        next_state{static_cast<float>(i) + 0.5F, 1.0F},
        action(i % 3),
        reward(10.0 * i),
        terminated(i % 4 == 0) {}

  std::vector<float> state;
  std::vector<float> next_state;
  int action;
  double reward;
  bool terminated;
};

int add_numbered(ReplayBuffer& buffer, int i, Pcg64& mask_rng) {
  const Numbered transition(i);
  return buffer.add(transition.state, transition.action, transition.reward, transition.next_state,
                    transition.terminated, mask_rng);
}

// A buffer that transitions 0 .. added - 1 went into, their masks drawn with a generator of
// `mask_seed`.
ReplayBuffer filled(int capacity, int added, int members = 1, double mask_prob = 1.0,
                    std::uint64_t mask_seed = 0) {
  ReplayBuffer buffer(capacity, kObservationSize, members, mask_prob);
  Pcg64 mask_rng(mask_seed);
  for (int i = 0; i < added; ++i) add_numbered(buffer, i, mask_rng);
  return buffer;
}

// Eq. 4's one-step target, at a discount that no reward or state of these tests equals.
constexpr ReturnHorizon kOneStep{.steps = 1, .gamma = 0.9F};

Minibatch sample_of(const ReplayBuffer& buffer, int batch_size, std::uint64_t seed,
                    ReturnHorizon horizon = kOneStep) {
  Pcg64 rng(seed);
  Minibatch batch;
  buffer.sample(batch_size, horizon, rng, batch);
  return batch;
}

// Which numbered transition a minibatch row holds (the first state entry is its number).
int number_of(const Minibatch& batch, int row) { return static_cast<int>(batch.states(row, 0)); }

Mask mask_of(const ReplayBuffer& buffer, int slot) {
  const auto mask = buffer.mask(slot);
  return {mask.begin(), mask.end()};
}

TEST(ReplayBuffer, FillsSlotsInOrderAndWrapsAroundToTheOldest) {
  ReplayBuffer buffer(3, kObservationSize, 1, 1.0);
  Pcg64 mask_rng(0);
  std::vector<int> slots;
  std::vector<int> sizes;
  for (int i = 0; i < 7; ++i) {
    slots.push_back(add_numbered(buffer, i, mask_rng));
    sizes.push_back(buffer.size());
  }
  EXPECT_EQ(slots, (std::vector<int>{0, 1, 2, 0, 1, 2, 0}));
  EXPECT_EQ(sizes, (std::vector<int>{1, 2, 3, 3, 3, 3, 3}));
  EXPECT_EQ(buffer.capacity(), 3);
}

TEST(ReplayBuffer, HoldsOnlyTheLastCapacityTransitionsOnceFull) {
  const Minibatch batch = sample_of(filled(3, 7), 300, 5);
  std::set<int> sampled;
  for (int b = 0; b < 300; ++b) sampled.insert(number_of(batch, b));
  EXPECT_EQ(sampled, (std::set<int>{4, 5, 6}));
}

TEST(ReplayBuffer, SamplesReturnTheTransitionStoredInTheirSlot) {
  ReplayBuffer buffer(8, kObservationSize, 3, 0.5);
  Pcg64 mask_rng(1);
  std::vector<int> number_in_slot(8);
  for (int i = 0; i < 11; ++i) number_in_slot[add_numbered(buffer, i, mask_rng)] = i;
  const Minibatch batch = sample_of(buffer, 64, 2);
  ASSERT_EQ(batch.slots.size(), 64U);
  for (int b = 0; b < 64; ++b) {
    const int slot = batch.slots[static_cast<std::size_t>(b)];
    const Numbered stored(number_in_slot[static_cast<std::size_t>(slot)]);
    const auto row = static_cast<std::size_t>(b);
    EXPECT_EQ(number_of(batch, b), number_in_slot[static_cast<std::size_t>(slot)]);
    EXPECT_EQ(batch.states(b, 1), stored.state[1]);
    EXPECT_EQ(batch.next_states(b, 0), stored.next_state[0]);
    EXPECT_EQ(batch.next_states(b, 1), stored.next_state[1]);
    EXPECT_EQ(batch.actions[row], stored.action);
    EXPECT_EQ(batch.rewards[row], static_cast<float>(stored.reward));
    EXPECT_EQ(batch.discounts[row], stored.terminated ? 0.0F : kOneStep.gamma);
    EXPECT_EQ(batch.last_slots[row], slot);
    for (int member = 0; member < 3; ++member) {
      EXPECT_EQ(batch.masks(b, member), buffer.mask(slot)[static_cast<std::size_t>(member)]);
    }
  }
}

TEST(ReplayBuffer, GroupsASampleByAction) {
  const Minibatch batch = sample_of(filled(30, 30), 50, 3);
  EXPECT_TRUE(std::is_sorted(batch.actions.begin(), batch.actions.end()));
  EXPECT_EQ(std::set<int>(batch.actions.begin(), batch.actions.end()), (std::set<int>{0, 1, 2}));
}

TEST(ReplayBuffer, SamplesEverySlotAboutEquallyOften) {
  const Minibatch batch = sample_of(filled(4, 4), 4000, 4);
  std::vector<int> counts(4);
  for (const int slot : batch.slots) ++counts[static_cast<std::size_t>(slot)];
  for (const int count : counts) {
    EXPECT_GT(count, 850);  // 1000 expected, standard deviation 27
    EXPECT_LT(count, 1150);
  }
}

TEST(ReplayBuffer, SamplingWithTheSameSeedRepeatsItself) {
  const ReplayBuffer buffer = filled(20, 20, 2, 0.5, 6);
  EXPECT_EQ(sample_of(buffer, 32, 9).slots, sample_of(buffer, 32, 9).slots);
  EXPECT_NE(sample_of(buffer, 32, 9).slots, sample_of(buffer, 32, 10).slots);
}

TEST(ReplayBuffer, MaskProbabilityOneGivesAllOnesAndDrawsNothing) {
  ReplayBuffer buffer(5, kObservationSize, 4, 1.0);
  EXPECT_TRUE(buffer.masks_all_ones());
  Pcg64 mask_rng(7);
  for (int i = 0; i < 5; ++i) add_numbered(buffer, i, mask_rng);
  for (int slot = 0; slot < 5; ++slot) EXPECT_EQ(mask_of(buffer, slot), Mask(4, 1));
  Pcg64 untouched(7);
  EXPECT_EQ(mask_rng.next_u64(), untouched.next_u64());
}

TEST(ReplayBuffer, MaskBitsAreOnWithTheMaskProbability) {
  constexpr int kTransitions = 2000;
  constexpr int kMembers = 10;
  const ReplayBuffer buffer = filled(kTransitions, kTransitions, kMembers, 0.3, 8);
  EXPECT_FALSE(buffer.masks_all_ones());
  int ones = 0;
  for (int slot = 0; slot < kTransitions; ++slot) {
    for (const auto bit : buffer.mask(slot)) {
      EXPECT_TRUE(bit == 0 || bit == 1);
      ones += bit;
    }
  }
  // 20 000 Bernoulli(0.3) bits: the rate's standard deviation is 0.0032.
  EXPECT_NEAR(ones / static_cast<double>(kTransitions * kMembers), 0.3, 0.02);
}

// The bits a generator seeded like the buffer's would give, `members` at a time.
std::vector<Mask> expected_masks(std::uint64_t seed, int count, int members, double p) {
  Pcg64 rng(seed);
  std::vector<Mask> masks;
  for (int i = 0; i < count; ++i) {
    Mask mask;
    for (int member = 0; member < members; ++member) mask.push_back(rng.bernoulli(p) ? 1 : 0);
    masks.push_back(mask);
  }
  return masks;
}

TEST(ReplayBuffer, PerTransitionDrawGivesEachTransitionTheNextBitsOfTheGenerator) {
  ReplayBuffer buffer(6, kObservationSize, 3, 0.5, MaskDraw::per_transition);
  Pcg64 mask_rng(11);
  buffer.start_episode();
  for (int i = 0; i < 6; ++i) add_numbered(buffer, i, mask_rng);
  const auto expected = expected_masks(11, 6, 3, 0.5);
  for (int slot = 0; slot < 6; ++slot) {
    EXPECT_EQ(mask_of(buffer, slot), expected[static_cast<std::size_t>(slot)]) << "slot " << slot;
  }
}

TEST(ReplayBuffer, PerEpisodeDrawSharesOneMaskAcrossAnEpisode) {
  ReplayBuffer buffer(12, kObservationSize, 3, 0.5, MaskDraw::per_episode);
  Pcg64 mask_rng(12);
  for (int episode = 0; episode < 4; ++episode) {
    buffer.start_episode();
    for (int t = 0; t < 3; ++t) add_numbered(buffer, 3 * episode + t, mask_rng);
  }
  // One draw of `members` bits per episode, at its first add().
  const auto expected = expected_masks(12, 4, 3, 0.5);
  for (int slot = 0; slot < 12; ++slot) {
    EXPECT_EQ(mask_of(buffer, slot), expected[static_cast<std::size_t>(slot / 3)])
        << "slot " << slot;
  }
  EXPECT_TRUE(std::any_of(expected.begin(), expected.end(), [&](const Mask& mask) {
    return mask != expected.front();
  })) << "the seed should give episodes different masks";
}

TEST(ReplayBuffer, PerEpisodeDrawWithoutStartEpisodeKeepsTheFirstMask) {
  ReplayBuffer buffer(5, kObservationSize, 4, 0.5, MaskDraw::per_episode);
  Pcg64 mask_rng(13);
  for (int i = 0; i < 5; ++i) add_numbered(buffer, i, mask_rng);
  const Mask first = expected_masks(13, 1, 4, 0.5).front();
  for (int slot = 0; slot < 5; ++slot) EXPECT_EQ(mask_of(buffer, slot), first);
}

TEST(ReplayBuffer, RejectsSizesThatAreNotPositive) {
  struct Sizes {
    int capacity, observation, members;
  };
  for (const Sizes size : {Sizes{0, 2, 1}, Sizes{4, 0, 1}, Sizes{4, 2, 0}, Sizes{-1, 2, 1}}) {
    EXPECT_THAT([&] { ReplayBuffer(size.capacity, size.observation, size.members, 1.0); },
                ThrowsMessage<Error>(HasSubstr("replay buffer needs positive sizes")))
        << size.capacity << " " << size.observation << " " << size.members;
  }
}

TEST(ReplayBuffer, RejectsObservationsOfAnotherSize) {
  ReplayBuffer buffer(4, kObservationSize, 1, 1.0);
  Pcg64 mask_rng(0);
  const std::vector<float> right(2, 0.0F);
  const std::vector<float> wrong(3, 0.0F);
  EXPECT_THAT([&] { buffer.add(wrong, 0, 0.0, right, false, mask_rng); },
              ThrowsMessage<Error>(HasSubstr("observations of size 2, got 3 and 2")));
  EXPECT_THROW(buffer.add(right, 0, 0.0, wrong, false, mask_rng), Error);
  EXPECT_EQ(buffer.size(), 0);
}

TEST(ReplayBuffer, RejectsActionsThatDoNotFitItsSixteenBits) {
  ReplayBuffer buffer(4, kObservationSize, 1, 1.0);
  Pcg64 mask_rng(0);
  const std::vector<float> observation(2, 0.0F);
  for (const int action : {-1, ReplayBuffer::kMaxAction + 1}) {
    EXPECT_THAT([&] { buffer.add(observation, action, 0.0, observation, false, mask_rng); },
                ThrowsMessage<Error>(HasSubstr("stores actions 0 to 65535")))
        << action;
  }
  buffer.add(observation, ReplayBuffer::kMaxAction, 0.0, observation, false, mask_rng);
  EXPECT_EQ(buffer.size(), 1);
}

TEST(ReplayBuffer, LoadsBackItsTransitionsAndMasksAcrossWordsOfBits) {
  // 23 transitions x 5 members: 115 mask bits, which straddle two 64-bit words.
  const ReplayBuffer saved = filled(/*capacity=*/30, /*added=*/23, /*members=*/5, 0.5, 7);
  ByteWriter out;
  saved.save(out);
  ReplayBuffer loaded(30, kObservationSize, 5, 0.5);
  ByteReader in(out.bytes(), "test");
  loaded.load(in);
  ASSERT_EQ(loaded.size(), 23);
  for (int slot = 0; slot < 23; ++slot) EXPECT_EQ(mask_of(loaded, slot), mask_of(saved, slot));
  const Minibatch expected = sample_of(saved, 16, 3);
  const Minibatch actual = sample_of(loaded, 16, 3);
  EXPECT_EQ(actual.actions, expected.actions);
  EXPECT_EQ(actual.masks, expected.masks);
  EXPECT_EQ(actual.states, expected.states);
}

// The checkpoint format keeps its layout from before the buffer stored actions in 16 bits and
// masks as bits: an int per action, a byte per mask bit.
TEST(ReplayBuffer, SavesActionsAsIntsAndMaskBitsAsBytes) {
  const ReplayBuffer saved = filled(/*capacity=*/8, /*added=*/3, /*members=*/2, 0.5, 11);
  ByteWriter out;
  saved.save(out);
  ByteReader in(out.bytes(), "test");
  for (const char* field : {"capacity", "observation size", "members", "next", "size"}) {
    in.get<int>(field);
  }
  // Numbered transitions are not one-hot: their observations are written whole.
  EXPECT_FALSE(in.get_bool("states one-hot"));
  in.get_array<float>("states");
  EXPECT_TRUE(in.get_bool("store of next states apart dense"));
  EXPECT_FALSE(in.get_bool("next states one-hot"));
  in.get_array<float>("next states");
  EXPECT_EQ(in.get_array<int>("actions"), (std::vector<int>{0, 1, 2}));
  in.get_array<float>("rewards");
  in.get_array<std::uint8_t>("terminated");
  std::vector<std::uint8_t> expected_masks;
  for (int slot = 0; slot < 3; ++slot) {
    for (const auto bit : mask_of(saved, slot)) expected_masks.push_back(bit);
  }
  EXPECT_EQ(in.get_array<std::uint8_t>("masks"), expected_masks);
}

// Episodes of 3, 4, 1 and 5 steps on a line, each step's s' the next step's s, into a buffer of
// 5: the s' that continue and the ones that end an episode (stored apart) both come back as
// added, also where the ring wraps, after a reload, and down to the sign of a zero.
class EpisodesInAReplayBuffer : public ::testing::Test {
 protected:
  static constexpr int kCapacity = 5;
  struct Added {
    std::vector<float> state, next_state;
  };

  void SetUp() override {
    float position = 0.0F;
    for (const int length : {3, 4, 1, 5}) {
      position += 100.0F;  // a reset elsewhere
      for (int step = 0; step < length; ++step) {
        add({position, 1.0F}, {position + 1.0F, step + 1 == length ? -0.0F : 1.0F});
        position += 1.0F;
      }
    }
  }
  void add(std::vector<float> state, std::vector<float> next_state) {
    const int slot = buffer_.add(state, 0, 0.0, next_state, false, mask_rng_);
    added_[slot] = {std::move(state), std::move(next_state)};
  }
  // Every slot's transition as sampled, checked bit for bit against what was added there.
  static void expect_as_added(const ReplayBuffer& buffer, const std::map<int, Added>& added) {
    const Minibatch batch = sample_of(buffer, 200, 5);
    std::set<int> seen;
    for (int b = 0; b < 200; ++b) {
      const Added& expected = added.at(batch.slots[static_cast<std::size_t>(b)]);
      seen.insert(batch.slots[static_cast<std::size_t>(b)]);
      for (int j = 0; j < kObservationSize; ++j) {
        EXPECT_EQ(std::bit_cast<std::uint32_t>(batch.next_states(b, j)),
                  std::bit_cast<std::uint32_t>(expected.next_state[static_cast<std::size_t>(j)]))
            << "slot " << batch.slots[static_cast<std::size_t>(b)] << " entry " << j;
        EXPECT_EQ(batch.states(b, j), expected.state[static_cast<std::size_t>(j)]);
      }
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(kCapacity));
  }

  ReplayBuffer buffer_{kCapacity, kObservationSize, 1, 1.0};
  Pcg64 mask_rng_{0};
  std::map<int, Added> added_;
};

TEST_F(EpisodesInAReplayBuffer, ReturnsEveryNextStateAsAdded) { expect_as_added(buffer_, added_); }

TEST_F(EpisodesInAReplayBuffer, ReturnsEveryNextStateAsAddedAfterAReload) {
  ByteWriter out;
  buffer_.save(out);
  ReplayBuffer loaded(kCapacity, kObservationSize, 1, 1.0);
  ByteReader in(out.bytes(), "test");
  loaded.load(in);
  expect_as_added(loaded, added_);
  // And goes on from there as the saved one does: a step that continues the last episode (its
  // s' was {413, -0}), then one that starts elsewhere.
  for (ReplayBuffer* buffer : {&buffer_, &loaded}) {
    buffer->add(std::vector<float>{413.0F, -0.0F}, 0, 0.0, std::vector<float>{7.0F, 7.0F}, false,
                mask_rng_);
    buffer->add(std::vector<float>{8.0F, 8.0F}, 0, 0.0, std::vector<float>{9.0F, 9.0F}, false,
                mask_rng_);
  }
  EXPECT_EQ(sample_of(loaded, 50, 9).next_states, sample_of(buffer_, 50, 9).next_states);
}

TEST_F(EpisodesInAReplayBuffer, TellsANextStateOfMinusZeroFromAFollowingStateOfZero) {
  add({413.0F, 0.0F}, {414.0F, 1.0F});  // the last s' was {413, -0}
  expect_as_added(buffer_, added_);
}

// Two episodes on a line, state i = {i, 0} and s' = {i + 1, 0}, reward i + 1: the first of four
// steps ends terminated, the second, of three, is the newest and starts in the state where the
// first ended (so only start_episode() tells them apart). Horizons of three steps at gamma 1/2.
class ReturnsOverSeveralSteps : public ::testing::Test {
 protected:
  ReturnsOverSeveralSteps() {
    Pcg64 mask_rng(0);
    for (int i = 0; i < 7; ++i) {
      if (i == 0 || i == 4) buffer_.start_episode();
      const std::vector<float> state{static_cast<float>(i), 0.0F};
      const std::vector<float> next_state{static_cast<float>(i + 1), 0.0F};
      buffer_.add(state, i % 2, i + 1.0, next_state, /*terminated=*/i == 3, mask_rng);
    }
  }

  struct Expected {
    float reward, discount;
    int last_slot;
  };
  // Every slot sampled, each row checked against what its slot's horizon holds.
  void expect_returns(ReplayBuffer& buffer, const std::vector<Expected>& by_slot) const {
    const Minibatch batch = sample_of(buffer, 200, 5, {.steps = 3, .gamma = 0.5F});
    std::set<int> seen;
    for (std::size_t b = 0; b < batch.slots.size(); ++b) {
      const int slot = batch.slots[b];
      const Expected& expected = by_slot[static_cast<std::size_t>(slot)];
      seen.insert(slot);
      EXPECT_EQ(batch.rewards[b], expected.reward) << "slot " << slot;
      EXPECT_EQ(batch.discounts[b], expected.discount) << "slot " << slot;
      EXPECT_EQ(batch.last_slots[b], expected.last_slot) << "slot " << slot;
      const auto row = static_cast<Eigen::Index>(b);
      EXPECT_EQ(batch.states(row, 0), static_cast<float>(slot));
      EXPECT_EQ(batch.next_states(row, 0), static_cast<float>(expected.last_slot + 1));
    }
    EXPECT_EQ(seen.size(), by_slot.size());
  }

  ReplayBuffer buffer_{8, kObservationSize, 1, 1.0};
  // slot: r_t + r_t+1 / 2 + r_t+2 / 4 over the steps that the episode has left, gamma^steps
  // (0 once terminated), and the slot whose s' the target bootstraps from.
  const std::vector<Expected> expected_{{2.75F, 0.125F, 2}, {4.5F, 0.0F, 3},    {5.0F, 0.0F, 3},
                                        {4.0F, 0.0F, 3},    {9.75F, 0.125F, 6}, {9.5F, 0.25F, 6},
                                        {7.0F, 0.5F, 6}};
};

TEST_F(ReturnsOverSeveralSteps, StopAtATerminalStateAnEpisodesStartAndTheNewestTransition) {
  expect_returns(buffer_, expected_);
}

TEST_F(ReturnsOverSeveralSteps, KeepWhereEachEpisodeStartsThroughASaveAndLoad) {
  ByteWriter out;
  buffer_.save(out);
  ReplayBuffer loaded(8, kObservationSize, 1, 1.0);
  ByteReader in(out.bytes(), "test");
  loaded.load(in);
  in.expect_end();
  expect_returns(loaded, expected_);
}

TEST(ReplayBuffer, RejectsSamplingWhenEmpty) {
  const ReplayBuffer buffer(4, kObservationSize, 1, 1.0);
  Pcg64 rng(0);
  Minibatch batch;
  EXPECT_THAT([&] { buffer.sample(2, kOneStep, rng, batch); },
              ThrowsMessage<Error>(HasSubstr("empty replay buffer")));
}

// Format version 1 wrote every observation whole, with no layout flags.
TEST(ReplayBuffer, LoadsFormatVersionOneWhichWroteEveryObservationWhole) {
  constexpr int kAdded = 3;
  const ReplayBuffer saved = filled(/*capacity=*/4, kAdded);
  ByteWriter version_one;
  for (const int size : {4, kObservationSize, 1, kAdded, kAdded}) version_one.put(size);
  std::vector<float> states, next_states, rewards;
  std::vector<int> actions;
  std::vector<std::uint8_t> terminated;
  for (int i = 0; i < kAdded; ++i) {
    const Numbered transition(i);
    states.insert(states.end(), transition.state.begin(), transition.state.end());
    next_states.insert(next_states.end(), transition.next_state.begin(),
                       transition.next_state.end());
    actions.push_back(transition.action);
    rewards.push_back(static_cast<float>(transition.reward));
    terminated.push_back(transition.terminated ? 1 : 0);
  }
  version_one.put_array(std::span<const float>(states));
  version_one.put_array(std::span<const float>(next_states));
  version_one.put_array(std::span<const int>(actions));
  version_one.put_array(std::span<const float>(rewards));
  version_one.put_array(std::span<const std::uint8_t>(terminated));
  const std::vector<std::uint8_t> masks(kAdded, 1), episode_mask(1, 1);
  version_one.put_array(std::span<const std::uint8_t>(masks));
  version_one.put_array(std::span<const std::uint8_t>(episode_mask));
  version_one.put_bool(false);

  ReplayBuffer loaded(4, kObservationSize, 1, 1.0);
  ByteReader in(version_one.bytes(), "test", /*format_version=*/1);
  loaded.load(in);
  in.expect_end();
  const Minibatch expected = sample_of(saved, 20, 4);
  const Minibatch read = sample_of(loaded, 20, 4);
  EXPECT_EQ(read.states, expected.states);
  EXPECT_EQ(read.next_states, expected.next_states);
  EXPECT_EQ(read.actions, expected.actions);
  EXPECT_EQ(read.rewards, expected.rewards);
  EXPECT_EQ(read.discounts, expected.discounts);
}

// DeepSea-50's observations: a one-hot of 2500 cells, an episode of 50 steps.
TEST(ReplayBuffer, KeepsOneHotObservationsInAFractionOfTheirDenseSizeAndReturnsThemAsAdded) {
  constexpr int kCells = 2500;
  constexpr int kCapacity = 1000;
  ReplayBuffer buffer(kCapacity, kCells, 1, 1.0);
  Pcg64 mask_rng(0);
  const auto cell = [](int step) {
    std::vector<float> one_hot(kCells, 0.0F);
    one_hot[static_cast<std::size_t>((step * 53) % kCells)] = 1.0F;
    return one_hot;
  };
  for (int step = 0; step < 3 * kCapacity; ++step) {
    const bool episode_ends = step % 50 == 49;
    buffer.add(cell(step), step % 2, 0.0, episode_ends ? cell(step + 7) : cell(step + 1),
               episode_ends, mask_rng);
  }
  EXPECT_LT(buffer.observation_bytes(), kCapacity * kCells * sizeof(float) / 100);

  ByteWriter out;
  buffer.save(out);
  EXPECT_LT(out.bytes().size(), kCapacity * kCells * sizeof(float) / 100);
  ReplayBuffer loaded(kCapacity, kCells, 1, 1.0);
  ByteReader in(out.bytes(), "test");
  loaded.load(in);
  for (const ReplayBuffer* stored : {&buffer, &loaded}) {
    const Minibatch batch = sample_of(*stored, 64, 3);
    for (int b = 0; b < 64; ++b) {
      const int step = 2 * kCapacity + batch.slots[static_cast<std::size_t>(b)];
      const bool episode_ends = step % 50 == 49;
      const auto state = cell(step);
      const auto next_state = episode_ends ? cell(step + 7) : cell(step + 1);
      EXPECT_EQ(batch.states.row(b), Eigen::Map<const Eigen::RowVectorXf>(state.data(), kCells));
      EXPECT_EQ(batch.next_states.row(b),
                Eigen::Map<const Eigen::RowVectorXf>(next_state.data(), kCells));
    }
  }
}

}  // namespace
}  // namespace hdrl

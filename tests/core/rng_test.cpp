#include "hdrl/rng.hpp"

#include <gtest/gtest.h>

#include <array>
#include <set>

namespace hdrl {
namespace {

// Test vectors from numpy 1.24: SeedSequence(0).generate_state(4, np.uint64) and the first raw
// outputs of PCG64(SeedSequence(0)).
TEST(SeedSequence, SeedZeroGeneratesNumpysState) {
  EXPECT_EQ(SeedSequence::from_seed(0).generate_state64(4),
            (std::vector<std::uint64_t>{15793235383387715774ULL, 12390638538380655177ULL,
                                        2361836109651742017ULL, 3188717715514472916ULL}));
}

TEST(SeedSequence, SixtyFourBitWordsPairThirtyTwoBitWordsLowFirst) {
  const auto sequence = SeedSequence::from_seed(12345);
  const auto halves = sequence.generate_state32(6);
  const auto words = sequence.generate_state64(3);
  for (std::size_t k = 0; k < words.size(); ++k) {
    EXPECT_EQ(words[k], halves[2 * k] | (std::uint64_t{halves[2 * k + 1]} << 32));
  }
}

TEST(SeedSequence, SeedAbove32BitsIsSplitIntoTwoWordsLeastSignificantFirst) {
  const std::array<std::uint32_t, 2> words{7, 1};
  EXPECT_EQ(SeedSequence::from_seed((std::uint64_t{1} << 32) | 7).generate_state64(4),
            SeedSequence(words).generate_state64(4));
  EXPECT_NE(SeedSequence::from_seed((std::uint64_t{1} << 32) | 7).generate_state64(4),
            SeedSequence::from_seed(7).generate_state64(4));
}

TEST(Pcg64, SeedZeroProducesNumpysFirstOutputs) {
  Pcg64 rng(0);
  EXPECT_EQ(rng.next_u64(), 11749869230777074271ULL);
  EXPECT_EQ(rng.next_u64(), 4976686463289251617ULL);
  EXPECT_EQ(rng.next_u64(), 755828109848996024ULL);
}

TEST(Pcg64, UniformMatchesGymnasiumsCartPoleResetDrawForSeedZero) {
  // Gymnasium's CartPole-v1 reset(seed=0): np_random.uniform(-0.05, 0.05, size=4).
  Pcg64 rng(0);
  EXPECT_EQ(rng.uniform(-0.05, 0.05), 0.013696168732145436);
  EXPECT_EQ(rng.uniform(-0.05, 0.05), -0.02302132862361297);
  EXPECT_EQ(rng.uniform(-0.05, 0.05), -0.045902647606380534);
  EXPECT_EQ(rng.uniform(-0.05, 0.05), -0.04834723644714709);
}

TEST(Pcg64, UniformUsesTheTop53BitsOfOneOutput) {
  Pcg64 raw(99);
  Pcg64 rng(99);
  for (int i = 0; i < 5; ++i) {
    const double unit = static_cast<double>(raw.next_u64() >> 11) * 0x1.0p-53;
    EXPECT_EQ(rng.uniform(2.0, 5.0), 2.0 + 3.0 * unit);
  }
}

TEST(Pcg64, ThirtyTwoBitDrawsTakeTheLowHalfThenTheHighHalf) {
  Pcg64 raw(5);
  Pcg64 rng(5);
  const std::uint64_t word = raw.next_u64();
  EXPECT_EQ(rng.next_u32(), static_cast<std::uint32_t>(word));
  EXPECT_EQ(rng.next_u32(), static_cast<std::uint32_t>(word >> 32));
  EXPECT_EQ(rng.next_u32(), static_cast<std::uint32_t>(raw.next_u64()));
}

TEST(Pcg64, IntegersStayInTheirHalfOpenRangeAndReachEveryValue) {
  Pcg64 rng(3);
  std::set<std::int64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t value = rng.integers(-3, 4);
    ASSERT_GE(value, -3);
    ASSERT_LT(value, 4);
    seen.insert(value);
  }
  EXPECT_EQ(seen.size(), 7U);
}

TEST(Pcg64, IntegersScaleA32BitWordByTheRange) {
  // Lemire's method: the high half of u32 * n, unless the low half falls in the rejection zone,
  // which for n = 10 needs a low half below 6 (a chance of about 1e-9).
  Pcg64 raw(11);
  Pcg64 rng(11);
  for (int i = 0; i < 4; ++i) {
    const std::uint64_t product = std::uint64_t{raw.next_u32()} * 10;
    EXPECT_EQ(rng.integers(0, 10), static_cast<std::int64_t>(product >> 32));
  }
}

TEST(Pcg64, SameSeedGivesTheSameStreamAndStreamsDiffer) {
  Pcg64 first = Pcg64::for_stream(42, 1);
  Pcg64 again = Pcg64::for_stream(42, 1);
  Pcg64 other = Pcg64::for_stream(42, 2);
  const std::uint64_t value = first.next_u64();
  EXPECT_EQ(value, again.next_u64());
  EXPECT_NE(value, other.next_u64());
}

}  // namespace
}  // namespace hdrl

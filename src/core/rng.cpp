#include "hdrl/rng.hpp"

#include <cmath>
#include <numbers>

namespace hdrl {
namespace {

constexpr std::uint32_t kInitA = 0x43b0d7e5;
constexpr std::uint32_t kMultA = 0x931e8875;
constexpr std::uint32_t kInitB = 0x8b51f9dd;
constexpr std::uint32_t kMultB = 0x58f38ded;
constexpr std::uint32_t kMixMultL = 0xca01f9dd;
constexpr std::uint32_t kMixMultR = 0x4973f715;
constexpr int kXShift = 16;

std::uint32_t mix(std::uint32_t x, std::uint32_t y) {
  std::uint32_t result = kMixMultL * x - kMixMultR * y;
  return result ^ (result >> kXShift);
}

constexpr Uint128 kPcgMultiplier =
    (static_cast<Uint128>(0x2360ED051FC65DA4ULL) << 64) | 0x4385DF649FCCF645ULL;

}  // namespace

SeedSequence::SeedSequence(std::span<const std::uint32_t> entropy) {
  std::uint32_t hash_constant = kInitA;
  auto hashmix = [&hash_constant](std::uint32_t value) {
    value ^= hash_constant;
    hash_constant *= kMultA;
    value *= hash_constant;
    return value ^ (value >> kXShift);
  };
  for (std::size_t i = 0; i < pool_.size(); ++i) {
    pool_[i] = hashmix(i < entropy.size() ? entropy[i] : 0U);
  }
  for (std::size_t src = 0; src < pool_.size(); ++src) {
    for (std::size_t dst = 0; dst < pool_.size(); ++dst) {
      if (src != dst) pool_[dst] = mix(pool_[dst], hashmix(pool_[src]));
    }
  }
  for (std::size_t extra = pool_.size(); extra < entropy.size(); ++extra) {
    for (auto& word : pool_) word = mix(word, hashmix(entropy[extra]));
  }
}

SeedSequence SeedSequence::from_seed(std::uint64_t seed) {
  const auto low = static_cast<std::uint32_t>(seed);
  const auto high = static_cast<std::uint32_t>(seed >> 32);
  if (high == 0) return SeedSequence(std::array{low});
  return SeedSequence(std::array{low, high});
}

std::vector<std::uint32_t> SeedSequence::generate_state32(std::size_t n_words) const {
  std::vector<std::uint32_t> words(n_words);
  std::uint32_t hash_constant = kInitB;
  for (std::size_t i = 0; i < n_words; ++i) {
    std::uint32_t value = pool_[i % pool_.size()];
    value ^= hash_constant;
    hash_constant *= kMultB;
    value *= hash_constant;
    words[i] = value ^ (value >> kXShift);
  }
  return words;
}

std::vector<std::uint64_t> SeedSequence::generate_state64(std::size_t n_words) const {
  const auto halves = generate_state32(2 * n_words);
  std::vector<std::uint64_t> words(n_words);
  for (std::size_t k = 0; k < n_words; ++k) {
    words[k] = halves[2 * k] | (static_cast<std::uint64_t>(halves[2 * k + 1]) << 32);
  }
  return words;
}

Pcg64::Pcg64(const SeedSequence& seed_sequence) {
  const auto words = seed_sequence.generate_state64(4);
  const Uint128 initial_state = (static_cast<Uint128>(words[0]) << 64) | words[1];
  const Uint128 initial_sequence = (static_cast<Uint128>(words[2]) << 64) | words[3];
  increment_ = (initial_sequence << 1) | 1U;
  state_ = 0;
  step();
  state_ += initial_state;
  step();
}

Pcg64 Pcg64::for_stream(std::uint64_t seed, std::uint32_t stream) {
  const std::array words{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         stream};
  return Pcg64(SeedSequence(words));
}

void Pcg64::save(ByteWriter& out) const {
  for (const Uint128 word : {state_, increment_}) {
    out.put(static_cast<std::uint64_t>(word >> 64));
    out.put(static_cast<std::uint64_t>(word));
  }
  out.put_bool(has_u32_);
  out.put(buffered_u32_);
}

Pcg64 Pcg64::load(ByteReader& in) {
  auto get_u128 = [&in](std::string_view field) {
    const auto high = in.get<std::uint64_t>(field);
    return (static_cast<Uint128>(high) << 64) | in.get<std::uint64_t>(field);
  };
  Pcg64 generator;
  generator.state_ = get_u128("generator state");
  generator.increment_ = get_u128("generator increment");
  if ((generator.increment_ & 1U) == 0) in.fail("a generator's increment is even (PCG64's is odd)");
  generator.has_u32_ = in.get_bool("generator buffer flag");
  generator.buffered_u32_ = in.get<std::uint32_t>("generator buffer");
  return generator;
}

void Pcg64::step() { state_ = state_ * kPcgMultiplier + increment_; }

std::uint64_t Pcg64::next_u64() {
  step();
  const auto high = static_cast<std::uint64_t>(state_ >> 64);
  const auto low = static_cast<std::uint64_t>(state_);
  const auto rotation = static_cast<unsigned>(state_ >> 122);
  const std::uint64_t folded = high ^ low;
  return (folded >> rotation) | (folded << ((64U - rotation) & 63U));
}

std::uint32_t Pcg64::next_u32() {
  if (has_u32_) {
    has_u32_ = false;
    return buffered_u32_;
  }
  const std::uint64_t fresh = next_u64();
  has_u32_ = true;
  buffered_u32_ = static_cast<std::uint32_t>(fresh >> 32);
  return static_cast<std::uint32_t>(fresh);
}

double Pcg64::uniform(double low, double high) {
  const double unit = static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
  return low + (high - low) * unit;
}

std::int64_t Pcg64::integers(std::int64_t low, std::int64_t high) {
  const auto range = static_cast<std::uint64_t>(high - low);
  if (range <= 1) return low;
  if (range - 1 <= 0xFFFFFFFFULL) {
    std::uint64_t product = static_cast<std::uint64_t>(next_u32()) * range;
    auto leftover = static_cast<std::uint32_t>(product);
    if (leftover < range) {
      const auto threshold = static_cast<std::uint32_t>((0x100000000ULL - range) % range);
      while (leftover < threshold) {
        product = static_cast<std::uint64_t>(next_u32()) * range;
        leftover = static_cast<std::uint32_t>(product);
      }
    }
    return low + static_cast<std::int64_t>(product >> 32);
  }
  // Ranges beyond 32 bits (not used by the environments): rejection on 64-bit words.
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  std::uint64_t draw = next_u64();
  while (draw >= limit) draw = next_u64();
  return low + static_cast<std::int64_t>(draw % range);
}

double Pcg64::normal() {
  // 1 - u keeps the logarithm's argument in (0, 1].
  const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform()));
  return radius * std::cos(2.0 * std::numbers::pi * uniform());
}

}  // namespace hdrl

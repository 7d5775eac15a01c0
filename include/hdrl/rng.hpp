#pragma once

// numpy's SeedSequence and PCG64 (XSL-RR 128/64), bit for bit, so that an environment reset with
// seed s starts where Gymnasium's reset(seed=s) starts. The same generator drives the agents.

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "hdrl/serialization.hpp"

namespace hdrl {

// 128-bit arithmetic is a GCC/Clang extension on 64-bit targets (x86-64 and aarch64 alike).
__extension__ typedef unsigned __int128 Uint128;

class SeedSequence {
 public:
  // entropy: 32-bit words, least significant first (numpy splits an integer seed this way).
  explicit SeedSequence(std::span<const std::uint32_t> entropy);
  static SeedSequence from_seed(std::uint64_t seed);

  std::vector<std::uint32_t> generate_state32(std::size_t n_words) const;
  std::vector<std::uint64_t> generate_state64(std::size_t n_words) const;

 private:
  std::array<std::uint32_t, 4> pool_{};
};

class Pcg64 {
 public:
  using result_type = std::uint64_t;

  explicit Pcg64(const SeedSequence& seed_sequence);
  explicit Pcg64(std::uint64_t seed) : Pcg64(SeedSequence::from_seed(seed)) {}
  // A generator for one purpose (agent, replay sampling, ...) derived from a run's seed:
  // SeedSequence([seed_lo, seed_hi, stream]) keeps the streams independent.
  static Pcg64 for_stream(std::uint64_t seed, std::uint32_t stream);

  std::uint64_t next_u64();
  // numpy's buffered 32-bit draw: the low half of a fresh 64-bit output, then its high half.
  std::uint32_t next_u32();

  // Generator.uniform(low, high): low + (high - low) * ((next >> 11) * 2^-53).
  double uniform(double low = 0.0, double high = 1.0);
  // Generator.integers(low, high), high exclusive (Lemire's method on 32-bit words when it fits).
  std::int64_t integers(std::int64_t low, std::int64_t high);
  // A standard normal draw (Box-Muller on two uniforms); not numpy's ziggurat, but reproducible.
  double normal();
  bool bernoulli(double p) { return uniform() < p; }

  // UniformRandomBitGenerator, for the standard library's algorithms.
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() { return next_u64(); }

  // The whole state, so that a loaded generator continues the saved one's sequence.
  void save(ByteWriter& out) const;
  static Pcg64 load(ByteReader& in);
  bool operator==(const Pcg64&) const = default;

 private:
  Pcg64() = default;
  void step();

  Uint128 state_ = 0;
  Uint128 increment_ = 0;
  bool has_u32_ = false;
  std::uint32_t buffered_u32_ = 0;
};

}  // namespace hdrl

// The kernels of one path (hdrl/hdc/kernels.hpp), written once in Eigen and compiled once per
// instruction set: HDRL_KERNEL_PATH names the path, and this file's flags pick Eigen's packets.
// Without HDRL_KERNEL_PATH it is the library's own compilation, the baseline path.

#ifndef HDRL_KERNEL_PATH
#define HDRL_KERNEL_PATH HDRL_BASELINE_KERNEL_PATH
#endif

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "hdrl/hdc/kernels.hpp"
#include "kernel_paths.hpp"
#include "sin_and_cos.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace hdrl {
namespace {

using Rows = Eigen::Map<RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;
using ConstRows = Eigen::Map<const RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;

Rows map(MatrixView m) { return {m.data, m.rows, m.cols, Eigen::OuterStride<>(m.stride)}; }
ConstRows map(ConstMatrixView m) {
  return {m.data, m.rows, m.cols, Eigen::OuterStride<>(m.stride)};
}

using Index = Eigen::Index;

// Blocks of a fixed number of floats, which Eigen computes as whole packets: stored whole, without
// peeling for alignment, so that each entry's result depends on its operands alone, not on where
// a row begins. A row's last, partial block is padded with zeros.
constexpr Index kLanes = kKernelLanes;
using Lanes = Eigen::Array<float, kLanes, 1>;

Lanes whole_lanes(const float* p) { return Eigen::Map<const Lanes>(p); }

// `count` values and zeros, which add nothing to a sum.
Lanes partial_lanes(const float* p, Index count) {
  Lanes v = Lanes::Zero();
  v.head(count) = Eigen::Map<const Eigen::ArrayXf>(p, count);
  return v;
}

using Packet = Eigen::internal::packet_traits<float>::type;
constexpr Index kPacketSize = Eigen::internal::packet_traits<float>::size;

// cos(phi) to `cosines` and sin(phi) to `sines`, each kLanes floats.
void write_cos_and_sin(const Lanes& phi, float* cosines, float* sines) {
  for (Index p = 0; p < kLanes; p += kPacketSize) {
    const auto [sin_p, cos_p] = sin_and_cos(Eigen::internal::ploadu<Packet>(phi.data() + p));
    Eigen::internal::pstoreu(cosines + p, cos_p);
    Eigen::internal::pstoreu(sines + p, sin_p);
  }
}

// Writes cos(phi) and sin(phi) at `start` of a feature row: `dim` cosines, then `dim` sines.
void store_phasors(const Lanes& phi, float* row, Index dim, Index start) {
  write_cos_and_sin(phi, row + start, row + dim + start);
}

// Eigen would compute a row's first and last few entries with the scalar std::cos and the rest
// with its packets, which round differently; through blocks every entry takes the packet code.
// GCC keeps the packet sine and cosine out of line, a call for each block; flattened into the
// loop they run a third faster, with the same operations and so the same values.
__attribute__((flatten)) void phasor_features(ConstMatrixView phases, const float* bias,
                                              MatrixView features) {
  const Index dim = phases.cols;
  const Index full_blocks_end = dim - dim % kLanes;
  for (Index r = 0; r < phases.rows; ++r) {
    const float* phase_row = phases.data + r * phases.stride;
    float* row = features.data + r * features.stride;
    for (Index start = 0; start < full_blocks_end; start += kLanes) {
      store_phasors(whole_lanes(phase_row + start) + whole_lanes(bias + start), row, dim, start);
    }
    if (full_blocks_end == dim) continue;
    const Index rest = dim - full_blocks_end;
    const Lanes phi = partial_lanes(phase_row + full_blocks_end, rest) +
                      partial_lanes(bias + full_blocks_end, rest);
    Lanes cosines;
    Lanes sines;
    write_cos_and_sin(phi, cosines.data(), sines.data());
    std::copy_n(cosines.data(), rest, row + full_blocks_end);
    std::copy_n(sines.data(), rest, row + dim + full_blocks_end);
  }
}

// sum + s x, rounded as Eigen's product rounds each term: one multiply-add instruction where the
// path has one, else a product and a sum.
Lanes multiply_add(float s, const Lanes& x, const Lanes& sum) {
  Lanes result;
  const Packet scale = Eigen::internal::pset1<Packet>(s);
  for (Index p = 0; p < kLanes; p += kPacketSize) {
    Eigen::internal::pstoreu(
        result.data() + p,
        Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(x.data() + p), scale,
                               Eigen::internal::ploadu<Packet>(sum.data() + p)));
  }
  return result;
}

// Rows row..row+Rows of the features, a block of phases at a time: each block of Theta's rows
// is read once for all of them.
template <int Rows>
void phasor_rows_of_product(ConstMatrixView states, ConstMatrixView theta, const float* bias,
                            MatrixView features, Index row) {
  const Index dim = theta.cols;
  for (Index start = 0; start < dim; start += kLanes) {
    std::array<Lanes, Rows> phases;
    for (Lanes& p : phases) p.setZero();
    for (Index j = 0; j < states.cols; ++j) {
      const Lanes theta_j = whole_lanes(theta.data + j * theta.stride + start);
      for (int i = 0; i < Rows; ++i) {
        phases[i] = multiply_add(states.data[(row + i) * states.stride + j], theta_j, phases[i]);
      }
    }
    const Lanes offsets = whole_lanes(bias + start);
    for (int i = 0; i < Rows; ++i) {
      store_phasors(phases[i] + offsets, features.data + (row + i) * features.stride, dim, start);
    }
  }
}

// Only for fuses_product's sizes (kernels.hpp), so every block is whole.
__attribute__((flatten)) void phasor_features_of_product(ConstMatrixView states,
                                                         ConstMatrixView theta, const float* bias,
                                                         MatrixView features) {
  Index row = 0;
  for (; row + 4 <= states.rows; row += 4) {
    phasor_rows_of_product<4>(states, theta, bias, features, row);
  }
  for (; row < states.rows; ++row) phasor_rows_of_product<1>(states, theta, bias, features, row);
}

void assign_product(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  map(out).noalias() = map(a) * map(b);
}

#if defined(__AVX512F__)
// The step's other products are skinny: k*m = 20 outputs a row over 2D = 4000 inputs, and an
// update of k rows from a run of about B/2 samples. Eigen's general product packs both operands
// into panels on every call, which at these shapes costs as much as the multiply-adds, so with
// AVX-512's 32 registers these kernels read the rows where they lie: in a b^T both operands run
// along the inner dimension, and a block of 4 x 5 outputs accumulates in 20 vectors of kLanes
// (5 columns: k = 10 sub-models are two blocks, where blocks of 4 left a block of 2).
// Every output's sum runs in the same order wherever its operands lie. With AVX2's 16 registers
// the blocks that fit gained nothing over Eigen's product, which the narrower paths keep.
float sum_of_lanes(const Lanes& v) {
  static_assert(kLanes == 16, "the halving below is written for 16 lanes");
  const Eigen::Array<float, 8, 1> halves = v.head<8>() + v.tail<8>();
  const Eigen::Array<float, 4, 1> quarters = halves.head<4>() + halves.tail<4>();
  return (quarters[0] + quarters[2]) + (quarters[1] + quarters[3]);
}

// out[row..row+Rows, col..col+Cols] = the dot products of a's rows with b's.
template <int Rows, int Cols>
void dot_block(MatrixView out, ConstMatrixView a, ConstMatrixView b, Index row, Index col) {
  std::array<std::array<Lanes, Cols>, Rows> sums;
  for (auto& sums_of_row : sums) {
    for (Lanes& sum : sums_of_row) sum.setZero();
  }
  const auto accumulate = [&](Index k, auto load) {
    std::array<Lanes, Rows> left;
    for (int i = 0; i < Rows; ++i) left[i] = load(a.data + (row + i) * a.stride + k);
    for (int j = 0; j < Cols; ++j) {
      const Lanes right = load(b.data + (col + j) * b.stride + k);
      for (int i = 0; i < Rows; ++i) sums[i][j] += left[i] * right;
    }
  };
  const Index whole = a.cols - a.cols % kLanes;
  for (Index k = 0; k < whole; k += kLanes) accumulate(k, whole_lanes);
  if (whole < a.cols) {
    accumulate(whole, [&](const float* p) { return partial_lanes(p, a.cols - whole); });
  }
  for (int i = 0; i < Rows; ++i) {
    for (int j = 0; j < Cols; ++j) {
      out.data[(row + i) * out.stride + col + j] = sum_of_lanes(sums[i][j]);
    }
  }
}

// Calls block.template operator()<Rows, Cols>(row, col) for blocks that tile a rows x cols output:
// 4 x 5 where they fit (5 columns: k = 10 sub-models are two blocks), then 2 and 1.
template <typename Block>
void in_blocks(Index rows, Index cols, Block&& block) {
  const auto along_row = [&]<int Rows>(Index row) {
    Index col = 0;
    for (; col + 5 <= cols; col += 5) block.template operator()<Rows, 5>(row, col);
    for (; col + 2 <= cols; col += 2) block.template operator()<Rows, 2>(row, col);
    for (; col < cols; ++col) block.template operator()<Rows, 1>(row, col);
  };
  Index row = 0;
  for (; row + 4 <= rows; row += 4) along_row.template operator()<4>(row);
  for (; row + 2 <= rows; row += 2) along_row.template operator()<2>(row);
  for (; row < rows; ++row) along_row.template operator()<1>(row);
}

void assign_product_transposed(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  in_blocks(a.rows, b.rows, [&]<int Rows, int Cols>(Index row, Index col) {
    dot_block<Rows, Cols>(out, a, b, row, col);
  });
}

// out[row..row+Rows, col..] += a[row..row+Rows] b over Vectors vectors of kLanes columns: each of
// b's rows is read once for the block's rows, and each entry of a once for all its vectors.
template <int Rows, int Vectors, typename Load, typename Store>
void add_to_block(MatrixView out, ConstMatrixView a, ConstMatrixView b, Index row, Index col,
                  Load load, Store store) {
  std::array<std::array<Lanes, Vectors>, Rows> sums;
  for (int i = 0; i < Rows; ++i) {
    for (int v = 0; v < Vectors; ++v) {
      sums[i][v] = load(out.data + (row + i) * out.stride + col + v * kLanes);
    }
  }
  for (Index l = 0; l < a.cols; ++l) {
    std::array<Lanes, Vectors> right;
    for (int v = 0; v < Vectors; ++v) right[v] = load(b.data + l * b.stride + col + v * kLanes);
    for (int i = 0; i < Rows; ++i) {
      const float coefficient = a.data[(row + i) * a.stride + l];
      for (int v = 0; v < Vectors; ++v) sums[i][v] += coefficient * right[v];
    }
  }
  for (int i = 0; i < Rows; ++i) {
    for (int v = 0; v < Vectors; ++v) {
      store(sums[i][v], out.data + (row + i) * out.stride + col + v * kLanes);
    }
  }
}

template <int Rows>
void add_to_rows(MatrixView out, ConstMatrixView a, ConstMatrixView b, Index row) {
  constexpr int kVectors = 4;
  const auto store_whole = [](const Lanes& v, float* p) { Eigen::Map<Lanes>{p} = v; };
  const Index whole = out.cols - out.cols % kLanes;
  Index col = 0;
  for (; col + kVectors * kLanes <= whole; col += kVectors * kLanes) {
    add_to_block<Rows, kVectors>(out, a, b, row, col, whole_lanes, store_whole);
  }
  for (; col < whole; col += kLanes) {
    add_to_block<Rows, 1>(out, a, b, row, col, whole_lanes, store_whole);
  }
  if (whole < out.cols) {
    const Index count = out.cols - whole;
    add_to_block<Rows, 1>(
        out, a, b, row, whole, [&](const float* p) { return partial_lanes(p, count); },
        [&](const Lanes& v, float* p) { std::copy_n(v.data(), count, p); });
  }
}

void add_product(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  Index row = 0;
  for (; row + 5 <= out.rows; row += 5) add_to_rows<5>(out, a, b, row);
  for (; row < out.rows; ++row) add_to_rows<1>(out, a, b, row);
}

// bf16_products: a b^T on bfloat16 operands. Each row is rounded once into pairs of bfloat16,
// zero-padded to whole vectors of 32, and vdpbf16ps multiplies 32 pairs and adds them into 16
// float sums: half the bytes and half the instructions of the float blocks above, in the same 4 x 5
// blocks. Every output sums in a fixed order.
constexpr Index kBf16Lanes = 32;

__attribute__((target("avx512bf16"))) void store_bf16_pairs(std::uint16_t* to, __m512 low,
                                                            __m512 high) {
  _mm512_storeu_si512(to, std::bit_cast<__m512i>(_mm512_cvtne2ps_pbh(high, low)));
}

__attribute__((target("avx512bf16"))) void round_rows_to_bf16(ConstMatrixView m, Index padded,
                                                              std::vector<std::uint16_t>& out) {
  out.resize(static_cast<std::size_t>(m.rows * padded));
  const Index whole = m.cols - m.cols % kBf16Lanes;
  for (Index r = 0; r < m.rows; ++r) {
    const float* row = m.data + r * m.stride;
    std::uint16_t* to = out.data() + r * padded;
    for (Index k = 0; k < whole; k += kBf16Lanes) {
      store_bf16_pairs(to + k, _mm512_loadu_ps(row + k), _mm512_loadu_ps(row + k + kLanes));
    }
    if (whole == padded) continue;
    const auto part = [&](Index from) {
      const Index count = std::clamp<Index>(m.cols - from, 0, kLanes);
      return _mm512_maskz_loadu_ps(static_cast<__mmask16>((1U << count) - 1U), row + from);
    };
    store_bf16_pairs(to + whole, part(whole), part(whole + kLanes));
  }
}

template <int Rows, int Cols>
__attribute__((target("avx512bf16"))) void bf16_dot_block(MatrixView out, const std::uint16_t* a,
                                                          const std::uint16_t* b, Index padded,
                                                          Index row, Index col) {
  // Plain arrays: std::array would drop the vector types' alignment attributes.
  __m512 sums[Rows][Cols];
  for (auto& sums_of_row : sums) {
    for (__m512& sum : sums_of_row) sum = _mm512_setzero_ps();
  }
  const auto load = [&](const std::uint16_t* p) {
    return std::bit_cast<__m512bh>(_mm512_loadu_si512(p));
  };
  for (Index k = 0; k < padded; k += kBf16Lanes) {
    __m512bh left[Rows];
    for (int i = 0; i < Rows; ++i) left[i] = load(a + (row + i) * padded + k);
    for (int j = 0; j < Cols; ++j) {
      const __m512bh right = load(b + (col + j) * padded + k);
      for (int i = 0; i < Rows; ++i) sums[i][j] = _mm512_dpbf16_ps(sums[i][j], left[i], right);
    }
  }
  for (int i = 0; i < Rows; ++i) {
    for (int j = 0; j < Cols; ++j) {
      out.data[(row + i) * out.stride + col + j] = _mm512_reduce_add_ps(sums[i][j]);
    }
  }
}

__attribute__((target("avx512bf16"))) void assign_product_transposed_bf16(MatrixView out,
                                                                          ConstMatrixView a,
                                                                          ConstMatrixView b) {
  // Grown to the largest operands and kept, so that a training step allocates nothing.
  thread_local std::vector<std::uint16_t> a_bf16;
  thread_local std::vector<std::uint16_t> b_bf16;
  const Index padded = (a.cols + kBf16Lanes - 1) / kBf16Lanes * kBf16Lanes;
  round_rows_to_bf16(a, padded, a_bf16);
  round_rows_to_bf16(b, padded, b_bf16);
  in_blocks(a.rows, b.rows, [&]<int Rows, int Cols>(Index row, Index col) {
    bf16_dot_block<Rows, Cols>(out, a_bf16.data(), b_bf16.data(), padded, row, col);
  });
}
#else
void assign_product_transposed(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  map(out).noalias() = map(a) * map(b).transpose();
}

void add_product(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  map(out).noalias() += map(a) * map(b);
}
#endif

}  // namespace
}  // namespace hdrl

#define HDRL_STRINGIFY_(x) #x
#define HDRL_STRINGIFY(x) HDRL_STRINGIFY_(x)

extern "C" const hdrl::KernelPath HDRL_KERNEL_PATH_SYMBOL(HDRL_KERNEL_PATH) = {
    .name = HDRL_STRINGIFY(HDRL_KERNEL_PATH),
    .phasor_features = &hdrl::phasor_features,
    .phasor_features_of_product = &hdrl::phasor_features_of_product,
    .assign_product = &hdrl::assign_product,
    .assign_product_transposed = &hdrl::assign_product_transposed,
    .add_product = &hdrl::add_product,
#if defined(__AVX512F__)
    .assign_product_transposed_bf16 = &hdrl::assign_product_transposed_bf16,
#else
    .assign_product_transposed_bf16 = nullptr,
#endif
};

#pragma once

// The HDC hot path (the encoder's product and cos/sin, the Q-values of a minibatch and the
// matrix products of the TD update), built once for every instruction set a portable build can
// meet on x86-64 (SSE2, AVX2+FMA, AVX-512) and chosen at run time: the widest that the CPU has,
// or the one that HDRL_KERNELS names (sse2, avx2, avx512), which may only be narrower. A native
// build and an aarch64 build have one path, the one they were compiled for ("native", "neon").
//
// The interface passes plain pointers, not Eigen types: every path is its own copy of Eigen,
// compiled for its instruction set and kept apart from the others (src/hdc/CMakeLists.txt).
// A path is deterministic; two paths agree to float rounding, not bit for bit.

#include <cstddef>
#include <span>
#include <string_view>

#include "hdrl/hdc/types.hpp"

namespace hdrl {

// A row-major float matrix whose rows are `stride` floats apart.
struct MatrixView {
  float* data;
  std::ptrdiff_t rows;
  std::ptrdiff_t cols;
  std::ptrdiff_t stride;
};
struct ConstMatrixView {
  const float* data;
  std::ptrdiff_t rows;
  std::ptrdiff_t cols;
  std::ptrdiff_t stride;
};

// Views of Eigen matrices and blocks that are row-major with contiguous rows (the ones of
// types.hpp), which the kernels read and write in place.
template <typename Derived>
ConstMatrixView view_of(const Eigen::DenseBase<Derived>& m) {
  static_assert(Derived::IsRowMajor && (Derived::Flags & Eigen::DirectAccessBit) != 0);
  const Derived& d = m.derived();
  eigen_assert(d.innerStride() == 1);
  return {d.data(), d.rows(), d.cols(), d.rows() == 1 ? d.cols() : d.outerStride()};
}
template <typename M>
MatrixView writable_view_of(M&& m) {
  const ConstMatrixView v = view_of(m);
  return {m.data(), v.rows, v.cols, v.stride};
}

struct KernelPath {
  std::string_view name;
  // features (B x 2D) = [cos(phi) | sin(phi)], phi = phases + 1 bias: phases B x D, bias D long.
  void (*phasor_features)(ConstMatrixView phases, const float* bias, MatrixView features);
  // The same features with phi = states theta + bias, where fuses_product(theta.rows,
  // theta.cols) (below): bit for bit what assign_product and then phasor_features make, without
  // writing the phases out and reading them back.
  void (*phasor_features_of_product)(ConstMatrixView states, ConstMatrixView theta,
                                     const float* bias, MatrixView features);
  // out = a b
  void (*assign_product)(MatrixView out, ConstMatrixView a, ConstMatrixView b);
  // out = a b^T
  void (*assign_product_transposed)(MatrixView out, ConstMatrixView a, ConstMatrixView b);
  // out += a b
  void (*add_product)(MatrixView out, ConstMatrixView a, ConstMatrixView b);
  // out = a b^T on bfloat16 operands (each rounded to the nearest value with 8 bits of mantissa)
  // with float sums, for the config key bf16_products; nullptr on a path without it, and it runs
  // only where the CPU has AVX512_BF16 (bf16_product_transposed below).
  void (*assign_product_transposed_bf16)(MatrixView out, ConstMatrixView a, ConstMatrixView b);
};

using ProductKernel = void (*)(MatrixView out, ConstMatrixView a, ConstMatrixView b);

// The kernels work in vectors of this many floats on every path, whatever its registers' width.
constexpr std::ptrdiff_t kKernelLanes = 16;

// `path`'s bfloat16 a b^T where this CPU runs it; throws hdrl::Error naming what is missing.
ProductKernel bf16_product_transposed(const KernelPath& path);

// With fewer than 8 inputs, Eigen's product sums each phase's terms in order, one multiply-add
// each, in every whole vector of kKernelLanes phases, which phasor_features_of_product repeats;
// from 8 inputs on it splits the terms over two sums, and a last, partial vector it sums otherwise.
// tests/hdc/kernels_test.cpp holds every path to this.
constexpr bool fuses_product(std::ptrdiff_t inputs, std::ptrdiff_t dim) {
  return inputs < 8 && dim % kKernelLanes == 0;
}

// The path in use: chosen on the first call, from HDRL_KERNELS or the CPU. Throws hdrl::Error
// when HDRL_KERNELS names a path that this build lacks or this CPU cannot run.
const KernelPath& kernels();

// The path that `requested` names (empty: the widest the CPU runs), by the same rules.
const KernelPath& choose_kernels(std::string_view requested);

// Every path of this build that this CPU runs, narrowest first.
std::span<const KernelPath* const> supported_kernels();

}  // namespace hdrl

// The kernels of one path (hdrl/hdc/kernels.hpp), written once in Eigen and compiled once per
// instruction set: HDRL_KERNEL_PATH names the path, and this file's flags pick Eigen's packets.
// Without HDRL_KERNEL_PATH it is the library's own compilation, the baseline path.

#ifndef HDRL_KERNEL_PATH
#define HDRL_KERNEL_PATH HDRL_BASELINE_KERNEL_PATH
#endif

#include <algorithm>

#include "hdrl/hdc/kernels.hpp"
#include "kernel_paths.hpp"

namespace hdrl {
namespace {

using Rows = Eigen::Map<RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;
using ConstRows = Eigen::Map<const RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;

Rows map(MatrixView m) { return {m.data, m.rows, m.cols, Eigen::OuterStride<>(m.stride)}; }
ConstRows map(ConstMatrixView m) {
  return {m.data, m.rows, m.cols, Eigen::OuterStride<>(m.stride)};
}

// Eigen would compute a row's first and last few entries with the scalar std::cos and the rest
// with its packets, which round differently, and where the packets begin would depend on the
// row's address. Through blocks of fixed size every entry takes the packet code, so that each
// feature depends on its phase alone (a fixed-size block is stored whole, without peeling for
// alignment); a row's last, partial block is padded.
constexpr Eigen::Index kBlock = 16;
using PhaseBlock = Eigen::Array<float, kBlock, 1>;

void phasor_features(ConstMatrixView phases, const float* bias, MatrixView features) {
  using Phases = Eigen::Map<const PhaseBlock>;
  using Features = Eigen::Map<PhaseBlock>;
  const Eigen::Index dim = phases.cols;
  const Eigen::Index full_blocks_end = dim - dim % kBlock;
  for (Eigen::Index r = 0; r < phases.rows; ++r) {
    const float* row = phases.data + r * phases.stride;
    float* cos_phi = features.data + r * features.stride;
    float* sin_phi = cos_phi + dim;
    for (Eigen::Index start = 0; start < full_blocks_end; start += kBlock) {
      const PhaseBlock phi = Phases(row + start) + Phases(bias + start);
      Features(cos_phi + start) = phi.cos();
      Features(sin_phi + start) = phi.sin();
    }
    if (full_blocks_end == dim) continue;
    const Eigen::Index rest = dim - full_blocks_end;
    PhaseBlock phi = PhaseBlock::Zero();
    phi.head(rest) = Eigen::Map<const Eigen::ArrayXf>(row + full_blocks_end, rest) +
                     Eigen::Map<const Eigen::ArrayXf>(bias + full_blocks_end, rest);
    const PhaseBlock cosines = phi.cos();
    const PhaseBlock sines = phi.sin();
    std::copy_n(cosines.data(), rest, cos_phi + full_blocks_end);
    std::copy_n(sines.data(), rest, sin_phi + full_blocks_end);
  }
}

void assign_product(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  map(out).noalias() = map(a) * map(b);
}

void assign_product_transposed(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  map(out).noalias() = map(a) * map(b).transpose();
}

void add_product(MatrixView out, ConstMatrixView a, ConstMatrixView b) {
  map(out).noalias() += map(a) * map(b);
}

}  // namespace
}  // namespace hdrl

#define HDRL_STRINGIFY_(x) #x
#define HDRL_STRINGIFY(x) HDRL_STRINGIFY_(x)

extern "C" const hdrl::KernelPath HDRL_KERNEL_PATH_SYMBOL(HDRL_KERNEL_PATH) = {
    .name = HDRL_STRINGIFY(HDRL_KERNEL_PATH),
    .phasor_features = &hdrl::phasor_features,
    .assign_product = &hdrl::assign_product,
    .assign_product_transposed = &hdrl::assign_product_transposed,
    .add_product = &hdrl::add_product,
};

#include "hdrl/hdc/phasor_encoder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numbers>

#include "hdrl/error.hpp"
#include "hdrl/hdc/kernels.hpp"
#include "hdrl/hdc/matrix_io.hpp"

namespace hdrl {

PhasorEncoder::PhasorEncoder(int input_size, int dim, bool bias_phase,
                             std::span<const double> obs_scale, Pcg64& rng)
    : theta_(input_size, dim), bias_(Eigen::RowVectorXf::Zero(dim)) {
  if (input_size <= 0 || dim <= 0) {
    throw Error(
        fmt::format("encoder needs a positive input size and dim, got {} and {}", input_size, dim));
  }
  const bool one_for_all = obs_scale.size() == 1;
  if (!obs_scale.empty() && !one_for_all &&
      obs_scale.size() != static_cast<std::size_t>(input_size)) {
    throw Error(
        fmt::format("obs_scale has {} values but the observation has {} (give one value for all "
                    "its entries, or one per entry)",
                    obs_scale.size(), input_size));
  }
  for (int j = 0; j < input_size; ++j) {
    const double scale = obs_scale.empty() ? 1.0
                         : one_for_all     ? obs_scale.front()
                                           : obs_scale[static_cast<std::size_t>(j)];
    for (int d = 0; d < dim; ++d) theta_(j, d) = static_cast<float>(scale * rng.normal());
  }
  if (bias_phase) {
    for (int d = 0; d < dim; ++d) {
      bias_(d) = static_cast<float>(rng.uniform(0.0, 2.0 * std::numbers::pi));
    }
  }
}

void PhasorEncoder::encode(const Eigen::Ref<const RowMatrix>& states, RowMatrix& features) const {
  if (states.cols() != theta_.rows()) {
    throw Error(
        fmt::format("encoder expects states of size {}, got {}", theta_.rows(), states.cols()));
  }
  const Eigen::Index rows = states.rows();
  const Eigen::Index d = theta_.cols();
  features.resize(rows, 2 * d);
  if (fuses_product(states.cols(), d)) {
    kernels().phasor_features_of_product(view_of(states), view_of(theta_), bias_.data(),
                                         writable_view_of(features));
    return;
  }
  // One scratch for every batch size (acting's one row, training's 2B), grown and never shrunk:
  // resizing it between the two would allocate on every call.
  if (phases_.rows() < rows) phases_.resize(rows, d);
  auto phases = phases_.topRows(rows);
  if (!encode_sparse_rows(states, phases)) {
    kernels().assign_product(writable_view_of(phases), view_of(states), view_of(theta_));
  }
  kernels().phasor_features(view_of(phases), bias_.data(), writable_view_of(features));
}

namespace {

// The index of values' first entry from `from` on that is not 0, or size if there is none.
// Blocks of kBlock entries are compared as vectors, and only the block that holds it entry by
// entry: the scan of a row is most of a one-hot minibatch's encoding.
Eigen::Index first_nonzero(const float* values, Eigen::Index size, Eigen::Index from) {
  constexpr Eigen::Index kBlock = 16;
  Eigen::Index start = from;
  for (; start + kBlock <= size; start += kBlock) {
    if ((Eigen::Map<const Eigen::Array<float, kBlock, 1>>(values + start) != 0.0F).any()) break;
  }
  const float* found =
      std::find_if(values + start, values + size, [](float v) { return v != 0.0F; });
  return found - values;
}

}  // namespace

// With one nonzero v at j, every term of the product but v * Theta_j is an exact zero, so the
// phases are v * Theta_j bit for bit whatever order the product sums in: a one-hot (DeepSea's
// N * N cells) costs one row of Theta, not n of them. A thermometer, v in its first k entries and
// 0 after (Chain's states), is v times the sum of Theta's first k rows, kept from the first such
// batch on: one row too, where the product's cost grows with n. Those sums run in the rows' order
// and so round otherwise than the blocked product. Any other pattern stays on the blocked
// product: the first row that has one ends the pass (a dense observation's first row, after a
// few entries), and the product overwrites what it wrote. One scan of each row decides and
// writes, so that a minibatch of DeepSea-50's 2500-cell rows is read once.
// "Nonzero" is `!= 0`, so a NaN is a nonzero entry that fits no pattern but the one-hot, and its
// phases come out NaN, as the product's would.
bool PhasorEncoder::encode_sparse_rows(const Eigen::Ref<const RowMatrix>& states,
                                       Eigen::Ref<RowMatrix> phases) const {
  const Eigen::Index size = states.cols();
  for (Eigen::Index b = 0; b < states.rows(); ++b) {
    const float* row = states.row(b).data();
    const Eigen::Index nonzero = first_nonzero(row, size, 0);
    if (nonzero == size) {
      phases.row(b).setZero();
      continue;
    }
    const float value = row[nonzero];
    if (first_nonzero(row, size, nonzero + 1) == size) {
      phases.row(b) = value * theta_.row(nonzero);
      continue;
    }
    if (nonzero != 0) return false;
    const Eigen::Index depth =
        std::find_if(row, row + size, [&](float v) { return v != value; }) - row;
    if (first_nonzero(row, size, depth) != size) return false;
    phases.row(b) = value * theta_row_sums().row(depth - 1);
  }
  return true;
}

const RowMatrix& PhasorEncoder::theta_row_sums() const {
  if (theta_row_sums_.size() == 0) {
    theta_row_sums_.resize(theta_.rows(), theta_.cols());
    theta_row_sums_.row(0) = theta_.row(0);
    for (Eigen::Index j = 1; j < theta_.rows(); ++j) {
      theta_row_sums_.row(j) = theta_row_sums_.row(j - 1) + theta_.row(j);
    }
  }
  return theta_row_sums_;
}

void PhasorEncoder::save(ByteWriter& out) const {
  put_matrix(out, theta_);
  put_matrix(out, bias_);
}

void PhasorEncoder::load(ByteReader& in) {
  get_matrix_into(in, theta_, "encoder Theta");
  theta_row_sums_.resize(0, 0);
  get_matrix_into(in, bias_, "encoder phase offsets");
}

}  // namespace hdrl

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
    throw Error(fmt::format(
        "obs_scale has {} values but the observation has {} (give one value for every entry, or "
        "one per entry)",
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
  // One scratch for every batch size (acting's one row, training's 2B), grown and never shrunk:
  // resizing it between the two would allocate on every call.
  if (phases_.rows() < rows) phases_.resize(rows, d);
  auto phases = phases_.topRows(rows);
  if (has_one_nonzero_at_most_per_row(states)) {
    scale_nonzero_rows(states, phases);
  } else {
    kernels().assign_product(writable_view_of(phases), view_of(states), view_of(theta_));
  }
  features.resize(rows, 2 * d);
  kernels().phasor_features(view_of(phases), bias_.data(), writable_view_of(features));
}

bool PhasorEncoder::has_one_nonzero_at_most_per_row(const Eigen::Ref<const RowMatrix>& states) {
  return ((states.array() != 0.0F).rowwise().count() <= 1).all();
}

// With one nonzero v at j, every term of the product but v * Theta_j is an exact zero, so the
// phases are v * Theta_j bit for bit whatever order the product sums in: a one-hot (DeepSea's
// N * N cells) costs one row of Theta, not n of them. Wider patterns (Chain's thermometer) stay
// on the blocked product, whose summation order a row-by-row sum would not reproduce.
// "Nonzero" is `!= 0` here as in the count above, so a NaN is the row's nonzero entry and its
// phases come out NaN, as the product's would.
void PhasorEncoder::scale_nonzero_rows(const Eigen::Ref<const RowMatrix>& states,
                                       Eigen::Ref<RowMatrix> phases) const {
  phases.setZero();
  for (Eigen::Index b = 0; b < states.rows(); ++b) {
    const auto row = states.row(b);
    const auto nonzero = std::find_if(row.begin(), row.end(), [](float v) { return v != 0.0F; });
    if (nonzero != row.end()) phases.row(b) = *nonzero * theta_.row(nonzero - row.begin());
  }
}

void PhasorEncoder::save(ByteWriter& out) const {
  put_matrix(out, theta_);
  put_matrix(out, bias_);
}

void PhasorEncoder::load(ByteReader& in) {
  get_matrix_into(in, theta_, "encoder Theta");
  get_matrix_into(in, bias_, "encoder phase offsets");
}

}  // namespace hdrl

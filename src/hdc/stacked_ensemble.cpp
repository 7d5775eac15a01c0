#include "hdrl/hdc/stacked_ensemble.hpp"

#include <fmt/format.h>

#include "hdrl/error.hpp"

namespace hdrl {

StackedEnsemble::StackedEnsemble(int members, int actions, int dim, ModelInit init,
                                 double prior_scale, Pcg64& rng)
    : members_(members), actions_(actions), dim_(dim) {
  if (members <= 0 || actions <= 0 || dim <= 0) {
    throw Error(fmt::format("ensemble needs positive sizes, got k={} m={} D={}", members, actions,
                            dim));
  }
  const Eigen::Index rows = Eigen::Index{members} * actions;
  const Eigen::Index cols = 2 * Eigen::Index{dim};
  // The paper draws model hypervectors and priors as real N(0, 1) and N(0, sigma^2): only the
  // real half is random, the imaginary half starts at zero.
  auto real_gaussian = [&](double scale) {
    RowMatrix m = RowMatrix::Zero(rows, cols);
    if (scale == 0.0) return m;
    for (Eigen::Index r = 0; r < rows; ++r) {
      for (Eigen::Index d = 0; d < dim; ++d) m(r, d) = static_cast<float>(scale * rng.normal());
    }
    return m;
  };
  const RowMatrix model = real_gaussian(init == ModelInit::normal ? 1.0 : 0.0);
  prior_ = real_gaussian(prior_scale);
  weights_ = model + prior_;
  target_weights_ = weights_;
}

void StackedEnsemble::q_values(const RowMatrix& features, RowMatrix& out) const {
  out.noalias() = features * weights_.transpose();
  out *= 1.0F / static_cast<float>(dim_);
}

Vector StackedEnsemble::member_q_values(int member,
                                        const Eigen::Ref<const Eigen::RowVectorXf>& feature) const {
  const auto rows = weights_.middleRows(Eigen::Index{member} * actions_, actions_);
  return (rows * feature.transpose()) / static_cast<float>(dim_);
}

void StackedEnsemble::td_update(const EncodedBatch& batch, float learning_rate, float gamma) {
  const Eigen::Index batch_size = batch.features.rows();
  const float inv_dim = 1.0F / static_cast<float>(dim_);
  online_q_.noalias() = batch.features * weights_.transpose();
  target_q_.noalias() = batch.next_features * target_weights_.transpose();

  coefficients_.setZero(weights_.rows(), batch_size);
  for (Eigen::Index b = 0; b < batch_size; ++b) {
    const int action = batch.actions[static_cast<std::size_t>(b)];
    const float reward = batch.rewards[static_cast<std::size_t>(b)];
    const bool terminal = batch.terminated[static_cast<std::size_t>(b)] != 0;
    for (int i = 0; i < members_; ++i) {
      const Eigen::Index first = Eigen::Index{i} * actions_;
      const float estimate = online_q_(b, first + action) * inv_dim;
      const float bootstrap =
          terminal ? 0.0F : gamma * target_q_.row(b).segment(first, actions_).maxCoeff() * inv_dim;
      const float mask = batch.masks == nullptr ? 1.0F : (*batch.masks)(b, i);
      coefficients_(first + action, b) = learning_rate * mask * (reward + bootstrap - estimate);
    }
  }
  weights_.noalias() += coefficients_ * batch.features;
}

void StackedEnsemble::sync_target() { target_weights_ = weights_; }

}  // namespace hdrl

#include "hdrl/hdc/stacked_ensemble.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hdrl/error.hpp"
#include "hdrl/hdc/kernels.hpp"
#include "hdrl/hdc/matrix_io.hpp"

namespace hdrl {

StackedEnsemble::StackedEnsemble(int members, int actions, int dim, ModelInit init,
                                 double prior_scale, Pcg64& rng)
    : members_(members), actions_(actions), dim_(dim) {
  if (members <= 0 || actions <= 0 || dim <= 0) {
    throw Error(
        fmt::format("ensemble needs positive sizes, got k={} m={} D={}", members, actions, dim));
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

void StackedEnsemble::use_bf16_products() { bf16_product_ = bf16_product_transposed(kernels()); }

void StackedEnsemble::q_product(MatrixView out, ConstMatrixView a, ConstMatrixView b) const {
  (bf16_product_ != nullptr ? bf16_product_ : kernels().assign_product_transposed)(out, a, b);
}

void StackedEnsemble::q_values(const RowMatrix& features, RowMatrix& out) const {
  out.resize(features.rows(), weights_.rows());
  q_product(writable_view_of(out), view_of(features), view_of(weights_));
  out *= 1.0F / static_cast<float>(dim_);
}

// Acting's m dot products stay in the library's own code: too little work to pay for the
// dispatch, and a matrix-vector kernel would sum in another order than a dot product does.
void StackedEnsemble::member_q_values(int member,
                                      const Eigen::Ref<const Eigen::RowVectorXf>& feature,
                                      std::span<float> q) const {
  for (int a = 0; a < actions_; ++a) {
    q[static_cast<std::size_t>(a)] =
        weights_.row(row(member, a)).dot(feature) / static_cast<float>(dim_);
  }
}

void StackedEnsemble::td_update(const EncodedBatch& batch, float learning_rate) {
  const Eigen::OuterStride<> row_stride(weights_.cols());
  update_rows(RowsView(weights_.data(), weights_.rows(), weights_.cols(), row_stride),
              ConstRowsView(target_weights_.data(), target_weights_.rows(), target_weights_.cols(),
                            row_stride),
              0, members_, batch, learning_rate);
}

void StackedEnsemble::td_update_member(int member, const EncodedBatch& batch, float learning_rate) {
  if (member < 0 || member >= members_) {
    throw Error(fmt::format("sub-model {} does not exist (k = {})", member, members_));
  }
  // Sub-model i's row for action a is row a*k + i: its m rows, k rows apart.
  const Eigen::OuterStride<> member_stride(Eigen::Index{members_} * weights_.cols());
  const Eigen::Index first = row(member, 0) * weights_.cols();
  update_rows(RowsView(weights_.data() + first, actions_, weights_.cols(), member_stride),
              ConstRowsView(target_weights_.data() + first, actions_, target_weights_.cols(),
                            member_stride),
              member, 1, batch, learning_rate);
}

void StackedEnsemble::update_rows(RowsView weights, ConstRowsView target, Eigen::Index first_member,
                                  Eigen::Index count, const EncodedBatch& batch,
                                  float learning_rate) {
  const Eigen::Index batch_size = batch.features.rows();
  const float inv_dim = 1.0F / static_cast<float>(dim_);
  const Eigen::Index k = count;
  // Runs of samples with the same action: each run needs only that action's k rows.
  auto for_each_action_run = [&](auto&& body) {
    for (Eigen::Index start = 0; start < batch_size;) {
      const int action = batch.actions[static_cast<std::size_t>(start)];
      Eigen::Index end = start + 1;
      while (end < batch_size && batch.actions[static_cast<std::size_t>(end)] == action) ++end;
      body(action, start, end - start);
      start = end;
    }
  };

  // Every estimate uses the model as it stands before the update.
  online_q_.resize(batch_size, k);
  for_each_action_run([&](int action, Eigen::Index start, Eigen::Index length) {
    q_product(writable_view_of(online_q_.middleRows(start, length)),
              view_of(batch.features.middleRows(start, length)),
              view_of(weights.middleRows(action * k, k)));
  });
  target_q_.resize(batch_size, target.rows());
  q_product(writable_view_of(target_q_), view_of(batch.next_features), view_of(target));

  coefficients_.resize(k, batch_size);
  for (Eigen::Index b = 0; b < batch_size; ++b) {
    const float reward = batch.rewards[static_cast<std::size_t>(b)];
    const float discount = batch.discounts[static_cast<std::size_t>(b)];
    for (Eigen::Index i = 0; i < k; ++i) {
      float best_next = target_q_(b, i);
      for (Eigen::Index a = 1; a < actions_; ++a)
        best_next = std::max(best_next, target_q_(b, a * k + i));
      const float target_value =
          reward + (discount == 0.0F ? 0.0F : discount * best_next * inv_dim);
      const float mask = batch.masks == nullptr ? 1.0F : (*batch.masks)(b, first_member + i);
      coefficients_(i, b) = learning_rate * mask * (target_value - online_q_(b, i) * inv_dim);
    }
  }
  for_each_action_run([&](int action, Eigen::Index start, Eigen::Index length) {
    kernels().add_product(writable_view_of(weights.middleRows(action * k, k)),
                          view_of(coefficients_.middleCols(start, length)),
                          view_of(batch.features.middleRows(start, length)));
  });
}

void StackedEnsemble::sync_target() { target_weights_ = weights_; }

void StackedEnsemble::save(ByteWriter& out) const {
  put_matrix(out, prior_);
  put_matrix(out, weights_);
  put_matrix(out, target_weights_);
}

void StackedEnsemble::load(ByteReader& in) {
  get_matrix_into(in, prior_, "model prior");
  get_matrix_into(in, weights_, "model weights");
  get_matrix_into(in, target_weights_, "target model weights");
}

}  // namespace hdrl

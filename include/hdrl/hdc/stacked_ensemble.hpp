#pragma once

// k HDC sub-models x m actions, stacked in one (m*k) x 2D real matrix so that all of them are
// evaluated and trained in the same matrix products (docs/method.md §4-5). Row a*k + i (see row())
// holds [Re | Im] of sub-model i's hypervector for action a: action-major, so that the k rows of
// one action are one block. QHD is the case k = 1 without prior.

#include <cstdint>
#include <span>

#include "hdrl/choices.hpp"
#include "hdrl/hdc/kernels.hpp"
#include "hdrl/hdc/types.hpp"
#include "hdrl/rng.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {

// A minibatch whose states are already encoded (B rows of [cos | sin] features). Samples that
// took the same action should be adjacent (ReplayBuffer::sample groups them): the update then
// runs one product per action instead of one per run of equal actions.
struct EncodedBatch {
  Eigen::Ref<const RowMatrix> features;       // B x 2D, states s
  Eigen::Ref<const RowMatrix> next_features;  // B x 2D, next states s'
  std::span<const int> actions;               // B
  std::span<const float> rewards;             // B: the return over each sample's horizon
  std::span<const float> discounts;           // B: the bootstrap's discount, 0 where terminal
  const RowMatrix* masks = nullptr;           // B x k bootstrap masks in {0, 1}; nullptr = all ones
};

class StackedEnsemble {
 public:
  StackedEnsemble(int members, int actions, int dim, ModelInit init, double prior_scale,
                  Pcg64& rng);

  int members() const { return members_; }
  int actions() const { return actions_; }
  int dim() const { return dim_; }

  // The row of weights() that holds sub-model `member`'s hypervector for `action`.
  Eigen::Index row(int member, int action) const {
    return Eigen::Index{action} * members_ + member;
  }

  // Eq. 5 for every (sub-model, action) pair: out is B x (m*k), column row(i, a).
  void q_values(const RowMatrix& features, RowMatrix& out) const;
  // Eq. 5 for one sub-model and one encoded state (1 x 2D): its m action values, into q (m long),
  // so that acting allocates nothing.
  void member_q_values(int member, const Eigen::Ref<const Eigen::RowVectorXf>& feature,
                       std::span<float> q) const;

  // Eq. 4 for all sub-models at once, each against its own delayed copy:
  // M_{i,a_b} += eta * mask_{b,i} * (q_{b,i} - qhat_{b,i}) * S_b, summed over the minibatch,
  // with q = r_b + discount_b * max_a' Qbar_i(S'_b, a') (q = r_b where discount_b is 0). All
  // estimates use the model as it stood before the update.
  void td_update(const EncodedBatch& batch, float learning_rate);
  // The same update for sub-model `member` alone, in products of its own m rows: what k separate
  // models would do (the stacking ablation of docs/method.md §5). Updating every member this way,
  // one after another, equals td_update() up to float rounding.
  void td_update_member(int member, const EncodedBatch& batch, float learning_rate);

  // The minibatch's Q-values from bfloat16 operands from now on (config key bf16_products);
  // throws hdrl::Error where this CPU or kernel path has no such product.
  void use_bf16_products();

  // The delayed (target) model becomes a copy of the current one.
  void sync_target();

  // M + P: what Eq. 5 uses. The prior P is fixed, so training M + P trains exactly M.
  const RowMatrix& weights() const { return weights_; }
  const RowMatrix& target_weights() const { return target_weights_; }
  const RowMatrix& prior() const { return prior_; }
  RowMatrix model() const { return weights_ - prior_; }

  // The prior, the model and its delayed copy; load() requires this ensemble's shape.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  // The rows of some sub-models, action-major like weights() itself: all of them, or one
  // sub-model's m rows, which lie k rows apart.
  using RowsView = Eigen::Map<RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;
  using ConstRowsView = Eigen::Map<const RowMatrix, Eigen::Unaligned, Eigen::OuterStride<>>;

  // Eq. 4 for the `count` sub-models from `first_member` on whose rows weights and target hold:
  // count = k (the stacked update) or 1 (one sub-model's).
  void update_rows(RowsView weights, ConstRowsView target, Eigen::Index first_member,
                   Eigen::Index count, const EncodedBatch& batch, float learning_rate);

  int members_;
  int actions_;
  int dim_;
  RowMatrix prior_;
  RowMatrix weights_;
  RowMatrix target_weights_;
  // a b^T of the minibatch's Q-values: the kernel path's float product unless bfloat16's.
  void q_product(MatrixView out, ConstMatrixView a, ConstMatrixView b) const;
  ProductKernel bf16_product_ = nullptr;
  // Scratch of td_update, kept to avoid allocations on the hot path.
  RowMatrix online_q_;      // B x k: Q_i(S_b, a_b)
  RowMatrix target_q_;      // B x (m*k)
  RowMatrix coefficients_;  // k x B
};

}  // namespace hdrl

// The stacked, batched matrix form of Eq. 4-5 against a literal per-sample, per-sub-model
// implementation in complex arithmetic.

#include "hdrl/hdc/stacked_ensemble.hpp"

#include <gtest/gtest.h>

#include <complex>
#include <vector>

namespace hdrl {
namespace {

using Complex = std::complex<double>;
// ReferenceModel[i][a][d]: sub-model i's complex hypervector (M + P) for action a.
using ReferenceModel = std::vector<std::vector<std::vector<Complex>>>;

constexpr int kMembers = 3;
constexpr int kActions = 2;
constexpr int kDim = 64;
constexpr int kBatch = 6;

ReferenceModel to_complex(const StackedEnsemble& ensemble, const RowMatrix& weights) {
  ReferenceModel model(kMembers, std::vector<std::vector<Complex>>(kActions));
  for (int i = 0; i < kMembers; ++i) {
    for (int a = 0; a < kActions; ++a) {
      for (int d = 0; d < kDim; ++d) {
        const auto r = ensemble.row(i, a);
        model[i][a].emplace_back(weights(r, d), weights(r, kDim + d));
      }
    }
  }
  return model;
}

std::vector<Complex> hypervector(const RowMatrix& features, int b) {
  std::vector<Complex> s;
  for (int d = 0; d < kDim; ++d) s.emplace_back(features(b, d), features(b, kDim + d));
  return s;
}

// Eq. 5: Q_i(S, a) = Re(S . conj(M_ia + P_ia)) / D.
double reference_q(const std::vector<Complex>& s, const std::vector<Complex>& w) {
  Complex sum = 0.0;
  for (int d = 0; d < kDim; ++d) sum += s[d] * std::conj(w[d]);
  return sum.real() / kDim;
}

RowMatrix random_features(Pcg64& rng, int rows) {
  RowMatrix features(rows, 2 * kDim);
  for (int b = 0; b < rows; ++b) {
    for (int d = 0; d < kDim; ++d) {
      const double phase = rng.uniform(0.0, 6.283185307179586);
      features(b, d) = static_cast<float>(std::cos(phase));
      features(b, kDim + d) = static_cast<float>(std::sin(phase));
    }
  }
  return features;
}

struct Fixture {
  Pcg64 rng{42};
  StackedEnsemble ensemble{kMembers, kActions, kDim, ModelInit::normal, 5.0, rng};
  RowMatrix features = random_features(rng, kBatch);
  RowMatrix next_features = random_features(rng, kBatch);
  std::vector<int> actions{0, 1, 1, 0, 1, 0};
  std::vector<float> rewards{1.0F, 0.5F, -1.0F, 0.0F, 2.0F, 1.0F};
  // Per sample, as a horizon of one, two or three steps gives them; 0 where it terminated.
  std::vector<float> discounts{0.99F, 0.9801F, 0.0F, 0.99F, 0.0F, 0.970299F};
  RowMatrix masks;

  Fixture() {
    masks = RowMatrix::Ones(kBatch, kMembers);
    masks(0, 1) = 0.0F;
    masks(3, 0) = 0.0F;
    masks(5, 2) = 0.0F;
    // A target that differs from the online model, so that the two cannot be confused.
    ensemble.sync_target();
    ensemble.td_update(batch(nullptr), 0.1F);
  }
  EncodedBatch batch(const RowMatrix* batch_masks) const {
    return {features, next_features, actions, rewards, discounts, batch_masks};
  }
};

TEST(StackedEnsemble, QValuesOfAMinibatchMatchEq5ForEverySubModelAndAction) {
  Fixture f;
  RowMatrix q;
  f.ensemble.q_values(f.features, q);
  const auto model = to_complex(f.ensemble, f.ensemble.weights());
  ASSERT_EQ(q.rows(), kBatch);
  ASSERT_EQ(q.cols(), kMembers * kActions);
  for (int b = 0; b < kBatch; ++b) {
    for (int i = 0; i < kMembers; ++i) {
      for (int a = 0; a < kActions; ++a) {
        EXPECT_NEAR(q(b, f.ensemble.row(i, a)),
                    reference_q(hypervector(f.features, b), model[i][a]), 1e-5);
      }
    }
  }
}

TEST(StackedEnsemble, OneSubModelsQValuesMatchTheStackedOnes) {
  Fixture f;
  RowMatrix q;
  f.ensemble.q_values(f.features, q);
  for (int i = 0; i < kMembers; ++i) {
    std::vector<float> member(kActions);
    f.ensemble.member_q_values(i, f.features.row(2), member);
    for (int a = 0; a < kActions; ++a) {
      EXPECT_NEAR(member[static_cast<std::size_t>(a)], q(2, f.ensemble.row(i, a)), 1e-6);
    }
  }
}

TEST(StackedEnsemble, TdUpdateMatchesThePerSamplePerSubModelEquation) {
  Fixture f;
  constexpr double kLearningRate = 0.05;
  const auto online = to_complex(f.ensemble, f.ensemble.weights());
  const auto target = to_complex(f.ensemble, f.ensemble.target_weights());
  auto expected = online;
  for (int b = 0; b < kBatch; ++b) {
    const auto s = hypervector(f.features, b);
    const auto s_next = hypervector(f.next_features, b);
    for (int i = 0; i < kMembers; ++i) {
      double best_next = -1e300;
      for (int a = 0; a < kActions; ++a)
        best_next = std::max(best_next, reference_q(s_next, target[i][a]));
      const double q_target = f.rewards[b] + f.discounts[b] * best_next;
      const double q_hat = reference_q(s, online[i][f.actions[b]]);
      const double step = kLearningRate * f.masks(b, i) * (q_target - q_hat);
      for (int d = 0; d < kDim; ++d) expected[i][f.actions[b]][d] += step * s[d];  // Eq. 4
    }
  }
  f.ensemble.td_update(f.batch(&f.masks), static_cast<float>(kLearningRate));
  const auto updated = to_complex(f.ensemble, f.ensemble.weights());
  for (int i = 0; i < kMembers; ++i) {
    for (int a = 0; a < kActions; ++a) {
      for (int d = 0; d < kDim; ++d) {
        EXPECT_NEAR(updated[i][a][d].real(), expected[i][a][d].real(), 1e-4);
        EXPECT_NEAR(updated[i][a][d].imag(), expected[i][a][d].imag(), 1e-4);
      }
    }
  }
}

TEST(StackedEnsemble, LeavesASubModelUntouchedWhereItsMaskIsZero) {
  Fixture f;
  RowMatrix masks = RowMatrix::Ones(kBatch, kMembers);
  masks.col(1).setZero();
  const RowMatrix before = f.ensemble.weights();
  f.ensemble.td_update(f.batch(&masks), 0.05F);
  const RowMatrix& after = f.ensemble.weights();
  for (int a = 0; a < kActions; ++a) {
    EXPECT_EQ(after.row(f.ensemble.row(1, a)), before.row(f.ensemble.row(1, a)));
    EXPECT_NE(after.row(f.ensemble.row(0, a)), before.row(f.ensemble.row(0, a)));
    EXPECT_NE(after.row(f.ensemble.row(2, a)), before.row(f.ensemble.row(2, a)));
  }
}

TEST(StackedEnsemble, UpdatingEachSubModelOnItsOwnEqualsTheStackedUpdate) {
  Fixture stacked;
  Fixture separate;
  ASSERT_EQ(stacked.ensemble.weights(), separate.ensemble.weights());
  stacked.ensemble.td_update(stacked.batch(&stacked.masks), 0.05F);
  for (int i = 0; i < kMembers; ++i) {
    separate.ensemble.td_update_member(i, separate.batch(&separate.masks), 0.05F);
  }
  EXPECT_NE(separate.ensemble.weights(), Fixture().ensemble.weights());
  EXPECT_TRUE(separate.ensemble.weights().isApprox(stacked.ensemble.weights(), 1e-6F));
}

TEST(StackedEnsemble, UpdatingOneSubModelLeavesTheOthersAndTheTargetAlone) {
  Fixture f;
  const RowMatrix before = f.ensemble.weights();
  const RowMatrix target = f.ensemble.target_weights();
  f.ensemble.td_update_member(1, f.batch(nullptr), 0.05F);
  EXPECT_EQ(f.ensemble.target_weights(), target);
  for (int a = 0; a < kActions; ++a) {
    EXPECT_EQ(f.ensemble.weights().row(f.ensemble.row(0, a)), before.row(f.ensemble.row(0, a)));
    EXPECT_NE(f.ensemble.weights().row(f.ensemble.row(1, a)), before.row(f.ensemble.row(1, a)));
    EXPECT_EQ(f.ensemble.weights().row(f.ensemble.row(2, a)), before.row(f.ensemble.row(2, a)));
  }
}

TEST(StackedEnsemble, DoesNotBootstrapFromATerminalNextState) {
  // One terminal sample with reward r: the step is eta * (r - qhat), whatever the target says.
  Fixture f;
  const std::vector<int> action{1};
  const std::vector<float> reward{3.0F};
  const std::vector<float> terminal{0.0F};
  const RowMatrix s = f.features.topRows(1);
  const RowMatrix s_next = f.next_features.topRows(1);
  RowMatrix q;
  f.ensemble.q_values(s, q);
  const RowMatrix before = f.ensemble.weights();
  f.ensemble.td_update({s, s_next, action, reward, terminal, nullptr}, 0.1F);
  for (int i = 0; i < kMembers; ++i) {
    const auto taken = f.ensemble.row(i, 1);
    const float step = 0.1F * (3.0F - q(0, taken));
    const RowMatrix expected = before.row(taken) + step * s.row(0);
    EXPECT_TRUE(f.ensemble.weights().row(taken).isApprox(expected.row(0), 1e-5F));
    EXPECT_EQ(f.ensemble.weights().row(f.ensemble.row(i, 0)), before.row(f.ensemble.row(i, 0)));
  }
}

TEST(StackedEnsemble, TrainsTheModelButNeverThePrior) {
  Fixture f;
  const RowMatrix prior = f.ensemble.prior();
  const RowMatrix model = f.ensemble.model();
  f.ensemble.td_update(f.batch(nullptr), 0.05F);
  EXPECT_EQ(f.ensemble.prior(), prior);
  EXPECT_NE(f.ensemble.model(), model);
  EXPECT_GT(prior.norm(), 0.0F);
}

TEST(StackedEnsemble, ZeroInitialisationWithoutPriorStartsAtZero) {
  Pcg64 rng(1);
  const StackedEnsemble qhd(1, 2, 100, ModelInit::zero, 0.0, rng);
  EXPECT_EQ(qhd.weights().norm(), 0.0F);
  EXPECT_EQ(qhd.prior().norm(), 0.0F);
}

TEST(StackedEnsemble, SyncTargetCopiesTheCurrentModel) {
  Fixture f;
  EXPECT_NE(f.ensemble.target_weights(), f.ensemble.weights());
  f.ensemble.sync_target();
  EXPECT_EQ(f.ensemble.target_weights(), f.ensemble.weights());
}

}  // namespace
}  // namespace hdrl

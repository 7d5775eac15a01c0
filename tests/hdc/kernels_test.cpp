// Every kernel path this CPU runs (hdrl/hdc/kernels.hpp) against double-precision references and
// against the baseline path, and each against itself: a path repeats its results bit for bit,
// wherever its operands lie in memory.

#include "hdrl/hdc/kernels.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "../support/error_of.hpp"
#include "hdrl/error.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

// A paper-sized minibatch: B = 2 x 32 rows, D = 2000, m * k = 20 model rows, n = 4 inputs. The
// odd sizes leave every path a remainder after its last full vector.
constexpr Eigen::Index kRows = 64;
constexpr Eigen::Index kDim = 2003;
constexpr Eigen::Index kModelRows = 21;
constexpr Eigen::Index kInputs = 4;

// cos and sin of phases as large as |Theta^T s + b| gets (obs_scale up to 10): every path's
// error against the exact value, and so two paths' difference, stays under this.
constexpr double kTrigTolerance = 2e-6;
// Products of length L in float: a relative error of a few L * 2^-24 of sum |a_i b_i|.
constexpr double kProductTolerance = 1e-5;

RowMatrix random_matrix(Eigen::Index rows, Eigen::Index cols, double scale, std::uint64_t seed) {
  Pcg64 rng(seed);
  RowMatrix m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = static_cast<float>(scale * rng.normal());
  }
  return m;
}

// The same values in a buffer that starts `shift` floats further on: a kernel's result must not
// depend on where its operands are aligned.
struct ShiftedCopy {
  ShiftedCopy(const RowMatrix& m, int shift)
      : storage(static_cast<std::size_t>(m.size() + shift)),
        view{storage.data() + shift, m.rows(), m.cols(), m.cols()} {
    std::memcpy(view.data, m.data(), sizeof(float) * static_cast<std::size_t>(m.size()));
  }
  ShiftedCopy(const ShiftedCopy&) = delete;  // view points into storage
  ShiftedCopy(ShiftedCopy&&) = default;
  std::vector<float> storage;
  MatrixView view;
  ConstMatrixView operand() const { return {view.data, view.rows, view.cols, view.stride}; }
  bool same_bits_as(const ShiftedCopy& other) const {
    return view.rows == other.view.rows && view.cols == other.view.cols &&
           std::memcmp(view.data, other.view.data,
                       sizeof(float) * static_cast<std::size_t>(view.rows * view.cols)) == 0;
  }
};

double max_abs_difference(const RowMatrix& a, const RowMatrix& b) {
  return (a.cast<double>() - b.cast<double>()).cwiseAbs().maxCoeff();
}

// |a b - reference| relative to (|a| |b|), the scale of each sum's rounding.
double relative_product_error(const RowMatrix& product, const Eigen::MatrixXd& reference,
                              const Eigen::MatrixXd& magnitude) {
  return ((product.cast<double>() - reference).cwiseAbs().array() / magnitude.array()).maxCoeff();
}

class EveryKernelPath : public ::testing::TestWithParam<const KernelPath*> {
 protected:
  const KernelPath& path() const { return *GetParam(); }
  static const KernelPath& baseline() { return *supported_kernels().front(); }

  RowMatrix phasor_features(const KernelPath& kernels, const RowMatrix& phases) const {
    RowMatrix features(phases.rows(), 2 * phases.cols());
    kernels.phasor_features(view_of(phases), bias_.data(), writable_view_of(features));
    return features;
  }

  const RowMatrix phases_ = random_matrix(kRows, kDim, 30.0, 1);
  const Eigen::RowVectorXf bias_ = random_matrix(1, kDim, 3.0, 7);  // b of U[0, 2 pi) and more
  const RowMatrix features_ = random_matrix(kRows, 2 * kDim, 1.0, 2);
  const RowMatrix weights_ = random_matrix(kModelRows, 2 * kDim, 1.0, 3);
  const RowMatrix states_ = random_matrix(kRows, kInputs, 1.0, 4);
  const RowMatrix theta_ = random_matrix(kInputs, kDim, 1.0, 5);
  const RowMatrix coefficients_ = random_matrix(kModelRows, kRows, 0.01, 6);
};

TEST_P(EveryKernelPath, EncodesPhasesPlusOffsetsAsTheirCosinesThenSines) {
  const RowMatrix features = phasor_features(path(), phases_);
  const RowMatrix offset = phases_.rowwise() + bias_;  // the same float sums as the kernel's
  const Eigen::ArrayXXd phi = offset.cast<double>().array();
  EXPECT_LE(max_abs_difference(features.leftCols(kDim), phi.cos().matrix().cast<float>()),
            kTrigTolerance);
  EXPECT_LE(max_abs_difference(features.rightCols(kDim), phi.sin().matrix().cast<float>()),
            kTrigTolerance);
}

// Phases of every size the encoder can meet and beyond: small and huge, near multiples of pi/4
// where the quadrant changes, and around the sizes at which the sine and cosine change their
// range reduction (kSharedReductionBelow, 16384, in src/hdc/sin_and_cos.hpp; Eigen's 18838,
// 25966, 71476 and 117436), in one row of blocks of 16 that mix them.
RowMatrix phases_of_every_size() {
  std::vector<float> values;
  Pcg64 rng(11);
  for (int i = 0; i < 4096; ++i) values.push_back(static_cast<float>(30.0 * rng.normal()));
  for (int i = -64; i <= 64; ++i) {
    const float edge = static_cast<float>(i * std::numbers::pi / 4);
    values.insert(values.end(), {std::nextafter(edge, -1e9f), edge, std::nextafter(edge, 1e9f)});
  }
  for (const float size : {0.0f, 1e-30f, 1e3f, 16383.99f, 16384.0f, 18838.0f, 25966.0f, 71476.0f,
                           117436.0f, 1e6f, 1e30f}) {
    values.insert(values.end(), {size, -size, std::nextafter(size, 0.0f)});
  }
  RowMatrix phases(1, static_cast<Eigen::Index>(values.size()));
  std::copy(values.begin(), values.end(), phases.data());
  return phases;
}

// `path`'s features of the phases alone (a zero offset): [cos(phases) | sin(phases)].
RowMatrix cosines_and_sines(const KernelPath& path, const RowMatrix& phases) {
  const Eigen::RowVectorXf zero_bias = Eigen::RowVectorXf::Zero(phases.cols());
  RowMatrix features(phases.rows(), 2 * phases.cols());
  path.phasor_features(view_of(phases), zero_bias.data(), writable_view_of(features));
  return features;
}

TEST_P(EveryKernelPath, EncodesPhasesOfEverySizeAsTheirCosinesAndSines) {
  const RowMatrix phases = phases_of_every_size();
  const RowMatrix features = cosines_and_sines(path(), phases);
  const Eigen::ArrayXXd phi = phases.cast<double>().array();
  EXPECT_LE(max_abs_difference(features.leftCols(phases.cols()), phi.cos().matrix().cast<float>()),
            kTrigTolerance);
  EXPECT_LE(max_abs_difference(features.rightCols(phases.cols()), phi.sin().matrix().cast<float>()),
            kTrigTolerance);
}

// The baseline path is compiled as this test is, so its Eigen is this file's: the encoder's sine
// and cosine from one shared range reduction must be Eigen's own sin and cos, bit for bit.
TEST(BaselineKernelPath, TakesEigensOwnSineAndCosineOfEveryPhaseBitForBit) {
  using Lanes = Eigen::Array<float, kKernelLanes, 1>;
  const RowMatrix phases = phases_of_every_size();
  const Eigen::Index dim = phases.cols();
  const RowMatrix features = cosines_and_sines(*supported_kernels().front(), phases);
  RowMatrix expected(1, 2 * dim);
  for (Eigen::Index start = 0; start < dim; start += kKernelLanes) {
    const Eigen::Index count = std::min<Eigen::Index>(kKernelLanes, dim - start);
    Lanes phi = Lanes::Zero();  // as the kernel pads a row's last block
    phi.head(count) = phases.row(0).segment(start, count).transpose().array() + 0.0f;
    const Lanes cosines = phi.cos();
    const Lanes sines = phi.sin();
    expected.row(0).segment(start, count) = cosines.head(count).matrix().transpose();
    expected.row(0).segment(dim + start, count) = sines.head(count).matrix().transpose();
  }
  for (Eigen::Index c = 0; c < 2 * dim; ++c) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(features(0, c)),
              std::bit_cast<std::uint32_t>(expected(0, c)))
        << (c < dim ? "cos(" : "sin(") << phases(0, c % dim) << ")";
  }
}

// Eigen's sin and cos are the same operations at every packet width with multiply-adds, so the
// x86-64 paths that have them, whose Eigen the test above cannot reach, must agree bit for bit.
TEST(MultiplyAddKernelPaths, TakeTheSameSineAndCosineOfEveryPhase) {
  std::vector<const KernelPath*> paths;
  for (const KernelPath* path : supported_kernels()) {
    if (path->name == "avx2" || path->name == "avx512") paths.push_back(path);
  }
  if (paths.size() < 2) GTEST_SKIP() << "this CPU or build has fewer than two such paths";
  const RowMatrix phases = phases_of_every_size();
  const RowMatrix narrower = cosines_and_sines(*paths[0], phases);
  const RowMatrix wider = cosines_and_sines(*paths[1], phases);
  EXPECT_EQ(std::memcmp(narrower.data(), wider.data(),
                        sizeof(float) * static_cast<std::size_t>(narrower.size())),
            0);
}

TEST_P(EveryKernelPath, AgreesWithTheBaselinePathOnTheFeatures) {
  EXPECT_LE(
      max_abs_difference(phasor_features(path(), phases_), phasor_features(baseline(), phases_)),
      2 * kTrigTolerance);
}

TEST_P(EveryKernelPath, MultipliesAsADoublePrecisionProductDoes) {
  RowMatrix phases(kRows, kDim);
  path().assign_product(writable_view_of(phases), view_of(states_), view_of(theta_));
  const Eigen::MatrixXd states = states_.cast<double>();
  const Eigen::MatrixXd theta = theta_.cast<double>();
  EXPECT_LE(relative_product_error(phases, states * theta, states.cwiseAbs() * theta.cwiseAbs()),
            kProductTolerance);

  RowMatrix q(kRows, kModelRows);
  path().assign_product_transposed(writable_view_of(q), view_of(features_), view_of(weights_));
  const Eigen::MatrixXd features = features_.cast<double>();
  const Eigen::MatrixXd weights = weights_.cast<double>();
  EXPECT_LE(relative_product_error(q, features * weights.transpose(),
                                   features.cwiseAbs() * weights.cwiseAbs().transpose()),
            kProductTolerance);
}

TEST_P(EveryKernelPath, AddsAProductIntoRowsOfALargerMatrixAndNothingElse) {
  // The update adds into one action's k rows of the model: a block whose rows are strided.
  RowMatrix model = weights_;
  const Eigen::Index first = 3;
  const Eigen::Index count = 7;
  path().add_product(writable_view_of(model.middleRows(first, count)),
                     view_of(coefficients_.topRows(count)), view_of(features_));
  const Eigen::MatrixXd coefficients = coefficients_.topRows(count).cast<double>();
  const Eigen::MatrixXd features = features_.cast<double>();
  const Eigen::MatrixXd expected =
      weights_.middleRows(first, count).cast<double>() + coefficients * features;
  const Eigen::MatrixXd magnitude = weights_.middleRows(first, count).cast<double>().cwiseAbs() +
                                    coefficients.cwiseAbs() * features.cwiseAbs();
  EXPECT_LE(relative_product_error(model.middleRows(first, count), expected, magnitude),
            kProductTolerance);
  EXPECT_EQ(model.topRows(first), weights_.topRows(first));
  EXPECT_EQ(model.bottomRows(kModelRows - first - count),
            weights_.bottomRows(kModelRows - first - count));
}

TEST_P(EveryKernelPath, ActsOnOneStateWithOneSubModelsRowsAsTheBatchProductDoes) {
  // Acting: one feature row against the m rows of one sub-model, k rows apart.
  const Eigen::Index members = 7;
  const Eigen::Index actions = kModelRows / members;
  std::vector<float> q(static_cast<std::size_t>(actions));
  const ConstMatrixView member_rows{weights_.data() + 2 * weights_.cols(), actions, weights_.cols(),
                                    members * weights_.cols()};
  path().assign_product_transposed({q.data(), 1, actions, actions}, view_of(features_.row(5)),
                                   member_rows);
  for (Eigen::Index a = 0; a < actions; ++a) {
    const double exact =
        features_.row(5).cast<double>().dot(weights_.row(a * members + 2).cast<double>());
    const double magnitude = features_.row(5).cast<double>().cwiseAbs().dot(
        weights_.row(a * members + 2).cast<double>().cwiseAbs());
    EXPECT_LE(std::abs(q[static_cast<std::size_t>(a)] - exact) / magnitude, kProductTolerance);
  }
}

TEST_P(EveryKernelPath, FusesTheEncodersProductWithThePhasorsBitForBitWhereItSaysItDoes) {
  for (const Eigen::Index dim : {16, 2000, 6000}) {
    for (Eigen::Index inputs = 1; fuses_product(inputs, dim); ++inputs) {
      for (const Eigen::Index rows : {1, 7, 64}) {
        const RowMatrix states = random_matrix(rows, inputs, 1.0, 10 + inputs);
        const RowMatrix theta = random_matrix(inputs, dim, 3.0, 20 + inputs);
        const Eigen::RowVectorXf bias = random_matrix(1, dim, 3.0, 30);
        RowMatrix phases(rows, dim);
        path().assign_product(writable_view_of(phases), view_of(states), view_of(theta));
        RowMatrix separate(rows, 2 * dim);
        path().phasor_features(view_of(phases), bias.data(), writable_view_of(separate));
        RowMatrix fused(rows, 2 * dim);
        path().phasor_features_of_product(view_of(states), view_of(theta), bias.data(),
                                          writable_view_of(fused));
        EXPECT_EQ(std::memcmp(fused.data(), separate.data(),
                              sizeof(float) * static_cast<std::size_t>(fused.size())),
                  0)
            << inputs << " inputs, D = " << dim << ", " << rows << " rows";
      }
    }
  }
}

TEST(FusedEncoding, IsChosenBelowEightInputsForWholeVectorsOfSixteenPhases) {
  EXPECT_TRUE(fuses_product(7, 2000));
  EXPECT_FALSE(fuses_product(8, 2000));
  EXPECT_FALSE(fuses_product(4, 2001));
}

// bfloat16 keeps 8 bits of each operand's mantissa, so each term is off by up to about 2^-8 of its
// size, and a sum by that much of sum |a_i b_i|.
constexpr double kBf16ProductTolerance = 1.0 / 128;

TEST_P(EveryKernelPath, MultipliesInBfloat16OnlyOnTheAvx512KernelsOfACpuThatHasIt) {
  if (path().assign_product_transposed_bf16 == nullptr) {
    EXPECT_THAT(testing::error_of([&] { bf16_product_transposed(path()); }),
                HasSubstr("bf16_products = true needs"));
    return;
  }
  ProductKernel product = nullptr;
  try {
    product = bf16_product_transposed(path());
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), HasSubstr("AVX512_BF16"));
    GTEST_SKIP() << "this CPU has no AVX512_BF16";
  }
  RowMatrix q(kRows, kModelRows);
  product(writable_view_of(q), view_of(features_), view_of(weights_));
  const Eigen::MatrixXd features = features_.cast<double>();
  const Eigen::MatrixXd weights = weights_.cast<double>();
  const double error = relative_product_error(q, features * weights.transpose(),
                                              features.cwiseAbs() * weights.cwiseAbs().transpose());
  EXPECT_LE(error, kBf16ProductTolerance);
  EXPECT_GT(error, kProductTolerance) << "rounded to bfloat16, the product is no float product";

  const ShiftedCopy shifted_features(features_, 3);
  const ShiftedCopy shifted_weights(weights_, 1);
  RowMatrix again(kRows, kModelRows);
  product(writable_view_of(again), shifted_features.operand(), shifted_weights.operand());
  EXPECT_EQ(again, q);
}

TEST_P(EveryKernelPath, RepeatsItsResultsBitForBitWhereverTheOperandsLie) {
  auto run_all = [&](int shift) {
    const ShiftedCopy phases(phases_, shift);
    const ShiftedCopy features(features_, shift);
    const ShiftedCopy weights(weights_, shift);
    std::vector<ShiftedCopy> out;
    out.reserve(4);
    out.emplace_back(RowMatrix(kRows, 2 * kDim), shift);
    path().phasor_features(phases.operand(), bias_.data(), out.back().view);
    out.emplace_back(RowMatrix(kRows, kModelRows), shift);
    path().assign_product_transposed(out.back().view, features.operand(), weights.operand());
    out.emplace_back(RowMatrix(1, kModelRows), shift);
    path().assign_product_transposed(out.back().view, {features.view.data, 1, 2 * kDim, 2 * kDim},
                                     weights.operand());
    out.emplace_back(weights_, shift);
    const ShiftedCopy coefficients(coefficients_, shift);
    path().add_product(out.back().view, coefficients.operand(), features.operand());
    return out;
  };
  const auto first = run_all(0);
  for (int shift : {0, 1, 3, 8}) {
    const auto again = run_all(shift);
    for (std::size_t i = 0; i < first.size(); ++i) {
      EXPECT_TRUE(first[i].same_bits_as(again[i])) << "result " << i << ", shift " << shift;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SupportedByThisCpu, EveryKernelPath,
                         ::testing::ValuesIn(supported_kernels().begin(),
                                             supported_kernels().end()),
                         [](const auto& param_info) {
                           return std::string(param_info.param->name);
                         });

TEST(KernelChoice, TakesTheWidestPathTheCpuRunsUnlessTold) {
  EXPECT_EQ(&choose_kernels(""), supported_kernels().back());
  for (const KernelPath* path : supported_kernels()) EXPECT_EQ(&choose_kernels(path->name), path);
}

TEST(KernelChoice, NamesThePathsOfTheBuildForAnUnknownName) {
  const std::string message = testing::error_of([] { choose_kernels("avx1024"); });
  EXPECT_THAT(message, HasSubstr("HDRL_KERNELS=avx1024 names no kernel path of this build"));
  EXPECT_THAT(message, HasSubstr(std::string(supported_kernels().front()->name)));
}

}  // namespace
}  // namespace hdrl

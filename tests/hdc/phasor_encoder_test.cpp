#include "hdrl/hdc/phasor_encoder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "hdrl/error.hpp"
#include "hdrl/hdc/kernels.hpp"

namespace hdrl {
namespace {

TEST(PhasorEncoder, EncodesEachDimensionAsTheExponentialOfItsPhase) {
  Pcg64 rng(7);
  const std::vector<double> scale{2.0, 0.5, 10.0};
  const PhasorEncoder encoder(3, 257, true, scale, rng);
  RowMatrix states(2, 3);
  states << 0.1F, -0.4F, 0.02F, -1.5F, 0.3F, 0.7F;
  RowMatrix features;
  encoder.encode(states, features);
  ASSERT_EQ(features.rows(), 2);
  ASSERT_EQ(features.cols(), 2 * 257);
  for (int b = 0; b < 2; ++b) {
    for (int d = 0; d < 257; ++d) {
      double phase = encoder.bias()(d);
      for (int j = 0; j < 3; ++j) phase += double{states(b, j)} * encoder.theta()(j, d);
      EXPECT_NEAR(features(b, d), std::cos(phase), 2e-5) << "b=" << b << " d=" << d;
      EXPECT_NEAR(features(b, 257 + d), std::sin(phase), 2e-5) << "b=" << b << " d=" << d;
    }
  }
}

TEST(PhasorEncoder, FoldsObsScaleIntoTheRowsOfTheta) {
  Pcg64 plain_rng(3);
  Pcg64 scaled_rng(3);
  const PhasorEncoder plain(2, 64, false, {}, plain_rng);
  const std::vector<double> scale{3.0, 0.25};
  const PhasorEncoder scaled(2, 64, false, scale, scaled_rng);
  for (int d = 0; d < 64; ++d) {
    EXPECT_FLOAT_EQ(scaled.theta()(0, d), 3.0F * plain.theta()(0, d));
    EXPECT_FLOAT_EQ(scaled.theta()(1, d), 0.25F * plain.theta()(1, d));
  }
}

TEST(PhasorEncoder, ScalesEveryEntryByASingleObsScaleValueAsByTheSameValueRepeated) {
  Pcg64 single_rng(9);
  Pcg64 repeated_rng(9);
  const std::vector<double> single{0.7};
  const std::vector<double> repeated(5, 0.7);
  const PhasorEncoder from_single(5, 128, true, single, single_rng);
  const PhasorEncoder from_repeated(5, 128, true, repeated, repeated_rng);
  RowMatrix states = RowMatrix::Random(3, 5) * 4.0F;
  RowMatrix single_features;
  RowMatrix repeated_features;
  from_single.encode(states, single_features);
  from_repeated.encode(states, repeated_features);
  EXPECT_TRUE(from_single.theta() == from_repeated.theta());
  EXPECT_TRUE(single_features == repeated_features);
  Pcg64 plain_rng(9);
  const PhasorEncoder plain(5, 128, true, {}, plain_rng);
  EXPECT_FALSE(from_single.theta() == plain.theta());
}

TEST(PhasorEncoder, GivesUnitMagnitudeInEveryDimension) {
  Pcg64 rng(1);
  const PhasorEncoder encoder(4, 1000, true, {}, rng);
  RowMatrix states = RowMatrix::Random(5, 4) * 3.0F;
  RowMatrix features;
  encoder.encode(states, features);
  const auto magnitude =
      features.leftCols(1000).array().square() + features.rightCols(1000).array().square();
  EXPECT_LT((magnitude - 1.0F).abs().maxCoeff(), 1e-5F);
}

TEST(PhasorEncoder, MakesDistantStatesNearlyOrthogonal) {
  // Re(S . conj(S')) / D of independent phasors has mean 0 and spread 1 / sqrt(2D).
  constexpr int kDim = 4000;
  constexpr int kPairs = 200;
  Pcg64 rng(11);
  const PhasorEncoder encoder(4, kDim, true, {}, rng);
  RowMatrix states(2 * kPairs, 4);
  for (int r = 0; r < states.rows(); ++r) {
    for (int j = 0; j < 4; ++j) states(r, j) = static_cast<float>(rng.uniform(-20.0, 20.0));
  }
  RowMatrix features;
  encoder.encode(states, features);
  double sum = 0.0;
  double sum_of_squares = 0.0;
  for (int p = 0; p < kPairs; ++p) {
    const double similarity = features.row(2 * p).dot(features.row(2 * p + 1)) / kDim;
    sum += similarity;
    sum_of_squares += similarity * similarity;
  }
  const double mean = sum / kPairs;
  const double spread = std::sqrt(sum_of_squares / kPairs - mean * mean);
  const double expected_spread = 1.0 / std::sqrt(2.0 * kDim);
  EXPECT_LT(std::abs(mean), 4.0 * expected_spread / std::sqrt(double{kPairs}));
  EXPECT_NEAR(spread, expected_spread, 0.25 * expected_spread);
  EXPECT_NEAR(features.row(0).dot(features.row(0)) / kDim, 1.0, 1e-4);
}

TEST(PhasorEncoder, MakesNearbyStatesSimilar) {
  Pcg64 rng(5);
  const PhasorEncoder encoder(1, 4000, true, {}, rng);
  RowMatrix states(2, 1);
  states << 0.0F, 0.3F;
  RowMatrix features;
  encoder.encode(states, features);
  // The kernel of N(0, 1) phases is exp(-|s - s'|^2 / 2).
  EXPECT_NEAR(features.row(0).dot(features.row(1)) / 4000.0, std::exp(-0.045), 0.03);
}

// A batch of one-hots takes the encoder's row-gathering path; one dense row added to it sends the
// whole batch through the matrix product. The one-hots' features must not tell the two apart.
TEST(PhasorEncoder, EncodesOneHotsBitForBitAsTheMatrixProductDoes) {
  Pcg64 rng(5);
  const std::vector<double> scale{0.05};
  const PhasorEncoder encoder(100, 300, true, scale, rng);
  for (const int rows : {1, 64}) {
    RowMatrix one_hots = RowMatrix::Zero(rows, 100);
    for (int r = 0; r < rows; ++r) one_hots(r, (7 * r) % 100) = r % 3 == 0 ? 1.0F : -2.5F;
    RowMatrix with_a_dense_row(rows + 1, 100);
    with_a_dense_row << one_hots, Eigen::RowVectorXf::LinSpaced(100, 0.3F, 1.0F);
    RowMatrix gathered;
    RowMatrix multiplied;
    encoder.encode(one_hots, gathered);
    encoder.encode(with_a_dense_row, multiplied);
    EXPECT_EQ(gathered, multiplied.topRows(rows)) << rows << " rows";
  }
}

TEST(PhasorEncoder, CarriesANaNThroughAOneHotsPhasesAsTheMatrixProductDoes) {
  Pcg64 rng(3);
  const PhasorEncoder encoder(20, 64, true, {}, rng);
  RowMatrix one_nan = RowMatrix::Zero(1, 20);
  one_nan(0, 4) = std::numeric_limits<float>::quiet_NaN();
  RowMatrix features;
  encoder.encode(one_nan, features);
  EXPECT_TRUE(features.array().isNaN().all());
}

TEST(PhasorEncoder, EncodesAOneHotAndAZeroStateAsTheExponentialOfTheirPhases) {
  Pcg64 rng(9);
  const PhasorEncoder encoder(40, 128, true, {}, rng);
  RowMatrix states = RowMatrix::Zero(2, 40);
  states(0, 31) = -1.25F;
  RowMatrix features;
  encoder.encode(states, features);
  for (int d = 0; d < 128; ++d) {
    const double phase = encoder.bias()(d) + -1.25 * encoder.theta()(31, d);
    EXPECT_NEAR(features(0, d), std::cos(phase), 2e-5) << "d=" << d;
    EXPECT_NEAR(features(0, 128 + d), std::sin(phase), 2e-5) << "d=" << d;
    EXPECT_NEAR(features(1, d), std::cos(encoder.bias()(d)), 2e-5) << "d=" << d;
    EXPECT_NEAR(features(1, 128 + d), std::sin(encoder.bias()(d)), 2e-5) << "d=" << d;
  }
}

// Chain's states: `value` in the first `depth` entries of 100, 0 after.
RowMatrix thermometers(const std::vector<int>& depths, float value = 1.0F) {
  RowMatrix states = RowMatrix::Zero(static_cast<Eigen::Index>(depths.size()), 100);
  for (std::size_t r = 0; r < depths.size(); ++r) {
    states.row(static_cast<Eigen::Index>(r)).head(depths[r]).setConstant(value);
  }
  return states;
}

TEST(PhasorEncoder, EncodesAThermometerAsTheExponentialOfItsPhase) {
  Pcg64 rng(4);
  const std::vector<double> scale{0.05};
  const PhasorEncoder encoder(100, 300, true, scale, rng);
  for (const float value : {1.0F, -2.5F}) {
    const std::vector<int> depths{2, 37, 100};
    RowMatrix features;
    encoder.encode(thermometers(depths, value), features);
    for (std::size_t r = 0; r < depths.size(); ++r) {
      const auto b = static_cast<Eigen::Index>(r);
      for (int d = 0; d < 300; ++d) {
        const double phase =
            encoder.bias()(d) + value * encoder.theta().col(d).head(depths[r]).cast<double>().sum();
        EXPECT_NEAR(features(b, d), std::cos(phase), 2e-5) << "depth " << depths[r] << ", d=" << d;
        EXPECT_NEAR(features(b, 300 + d), std::sin(phase), 2e-5)
            << "depth " << depths[r] << ", d=" << d;
      }
    }
  }
}

TEST(PhasorEncoder, EncodesEachThermometerOfABatchAsItDoesAlone) {
  Pcg64 rng(6);
  const PhasorEncoder encoder(100, 300, true, {}, rng);
  const std::vector<int> depths{1, 2, 50, 99, 100, 0};
  RowMatrix batch;
  encoder.encode(thermometers(depths), batch);
  for (std::size_t r = 0; r < depths.size(); ++r) {
    RowMatrix alone;
    encoder.encode(thermometers({depths[r]}), alone);
    EXPECT_EQ(alone, batch.row(static_cast<Eigen::Index>(r))) << "depth " << depths[r];
  }
}

// A gap, a second value or a NaN makes a row no thermometer, and its batch goes through the
// blocked product, thermometers and all.
TEST(PhasorEncoder, EncodesABatchWithARowThatIsNoThermometerByTheMatrixProduct) {
  Pcg64 rng(8);
  const PhasorEncoder encoder(100, 320, true, {}, rng);
  for (const float odd : {0.0F, 0.5F, std::numeric_limits<float>::quiet_NaN()}) {
    RowMatrix states = thermometers({30, 60, 1});
    states(1, 20) = odd;
    RowMatrix phases(3, 320);
    kernels().assign_product(writable_view_of(phases), view_of(states), view_of(encoder.theta()));
    RowMatrix expected(3, 640);
    kernels().phasor_features(view_of(phases), encoder.bias().data(), writable_view_of(expected));
    RowMatrix features;
    encoder.encode(states, features);
    ASSERT_EQ(features.size(), expected.size());
    EXPECT_EQ(std::memcmp(features.data(), expected.data(),
                          sizeof(float) * static_cast<std::size_t>(expected.size())),
              0)
        << "entry 20 of 60 set to " << odd;
    EXPECT_EQ(features.row(1).array().isNaN().all(), std::isnan(odd));
  }
}

TEST(PhasorEncoder, EncodesThermometersWithTheThetaItLoaded) {
  Pcg64 first_rng(1);
  Pcg64 second_rng(2);
  PhasorEncoder loader(100, 300, true, {}, first_rng);
  const PhasorEncoder saved(100, 300, true, {}, second_rng);
  const RowMatrix states = thermometers({3, 70});
  RowMatrix before;
  loader.encode(states, before);  // sums the first Theta's rows
  ByteWriter out;
  saved.save(out);
  ByteReader in(out.bytes(), "test");
  loader.load(in);
  RowMatrix loaded;
  RowMatrix expected;
  loader.encode(states, loaded);
  saved.encode(states, expected);
  EXPECT_NE(before, expected);
  EXPECT_EQ(loaded, expected);
}

TEST(PhasorEncoder, RejectsAnObsScaleOfTheWrongLengthNamingBothLengths) {
  Pcg64 rng(1);
  const std::vector<double> scale{1.0, 2.0};
  EXPECT_THAT([&] { PhasorEncoder(4, 10, true, scale, rng); },
              ::testing::ThrowsMessage<Error>(
                  ::testing::HasSubstr("obs_scale has 2 values but the observation has 4")));
}

TEST(PhasorEncoder, RejectsStatesOfTheWrongSize) {
  Pcg64 rng(1);
  const PhasorEncoder encoder(4, 10, true, {}, rng);
  RowMatrix features;
  EXPECT_THROW(encoder.encode(RowMatrix::Zero(1, 3), features), Error);
}

}  // namespace
}  // namespace hdrl

#include "hdrl/replay/observation_rows.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

namespace hdrl {
namespace {

constexpr int kRows = 4;
constexpr int kWidth = 6;

std::vector<std::uint32_t> bits_of_row(const ObservationRows& rows, int row) {
  Eigen::RowVectorXf read(kWidth);
  rows.copy_row(row, read);
  std::vector<std::uint32_t> bits;
  for (int column = 0; column < kWidth; ++column) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(rows.at(row, column)),
              std::bit_cast<std::uint32_t>(read(column)));
    bits.push_back(std::bit_cast<std::uint32_t>(read(column)));
  }
  return bits;
}

std::vector<std::uint32_t> bits_of(const std::vector<float>& values) {
  std::vector<std::uint32_t> bits;
  for (const float value : values) bits.push_back(std::bit_cast<std::uint32_t>(value));
  return bits;
}

TEST(ObservationRows, KeepsOneHotRowsAsTheirOneEntry) {
  ObservationRows rows(kRows, kWidth);
  const std::vector<std::vector<float>> set{
      {0, 0, 0, 1, 0, 0}, {0, 0, 0, 0, 0, 0}, {-2.5F, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 7}};
  for (int row = 0; row < kRows; ++row) rows.set(row, set[static_cast<std::size_t>(row)]);
  EXPECT_FALSE(rows.dense());
  EXPECT_LT(rows.bytes(), kRows * kWidth * sizeof(float));
  for (int row = 0; row < kRows; ++row) {
    EXPECT_EQ(bits_of_row(rows, row), bits_of(set[static_cast<std::size_t>(row)])) << row;
  }
}

TEST(ObservationRows, TurnsDenseAtTheFirstRowThatIsNotOneHotAndKeepsTheRowsBefore) {
  ObservationRows rows(kRows, kWidth);
  const std::vector<float> one_hot{0, 0, 3, 0, 0, 0};
  const std::vector<float> two_hot{1, 0, 0, 0, 0, 1};
  rows.set(0, one_hot);
  rows.set(2, two_hot);
  EXPECT_TRUE(rows.dense());
  EXPECT_EQ(rows.bytes(), kRows * kWidth * sizeof(float));
  EXPECT_EQ(bits_of_row(rows, 0), bits_of(one_hot));
  EXPECT_EQ(bits_of_row(rows, 2), bits_of(two_hot));
  rows.set(0, one_hot);  // and stays dense
  EXPECT_TRUE(rows.dense());
  EXPECT_EQ(bits_of_row(rows, 0), bits_of(one_hot));
}

TEST(ObservationRows, CountsMinusZeroAsAnEntryAndReadsItBackAsMinusZero) {
  ObservationRows rows(kRows, kWidth);
  const std::vector<float> minus_zero_only{0, -0.0F, 0, 0, 0, 0};
  rows.set(1, minus_zero_only);
  EXPECT_FALSE(rows.dense());
  EXPECT_EQ(bits_of_row(rows, 1), bits_of(minus_zero_only));
  const std::vector<float> minus_zero_and_one{0, -0.0F, 0, 1, 0, 0};
  rows.set(3, minus_zero_and_one);
  EXPECT_TRUE(rows.dense());
  EXPECT_EQ(bits_of_row(rows, 3), bits_of(minus_zero_and_one));
  EXPECT_EQ(bits_of_row(rows, 1), bits_of(minus_zero_only));
}

}  // namespace
}  // namespace hdrl

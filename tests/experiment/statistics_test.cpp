#include "hdrl/experiment/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

TEST(SpreadOf, GivesMeanSampleDeviationMedianAndStudentInterval) {
  const std::vector<double> values{2.0, 4.0, 4.0, 5.0, 10.0};
  const Spread spread = spread_of(values);
  EXPECT_EQ(spread.n, 5);
  EXPECT_DOUBLE_EQ(spread.mean, 5.0);
  EXPECT_DOUBLE_EQ(spread.median, 4.0);
  // Squares about the mean: 9 + 1 + 1 + 0 + 25 = 36 over n - 1 = 4.
  ASSERT_TRUE(spread.sd.has_value());
  EXPECT_DOUBLE_EQ(*spread.sd, 3.0);
  const double half_width = 2.776 * 3.0 / std::sqrt(5.0);
  EXPECT_DOUBLE_EQ(*spread.ci95_low, 5.0 - half_width);
  EXPECT_DOUBLE_EQ(*spread.ci95_high, 5.0 + half_width);
}

TEST(SpreadOf, TakesTheMiddlePairsMeanAsTheMedianOfAnEvenCount) {
  const std::vector<double> values{7.0, 1.0, 3.0, 100.0};
  EXPECT_DOUBLE_EQ(spread_of(values).median, 5.0);
}

TEST(SpreadOf, LeavesDeviationAndIntervalUndefinedForOneValue) {
  const std::vector<double> values{42.0};
  const Spread spread = spread_of(values);
  EXPECT_DOUBLE_EQ(spread.mean, 42.0);
  EXPECT_FALSE(spread.sd.has_value());
  EXPECT_FALSE(spread.ci95_low.has_value());
}

TEST(SpreadOf, RejectsNoValues) { EXPECT_THROW(spread_of(std::vector<double>{}), Error); }

TEST(StudentT975, NarrowsWithMoreDegreesOfFreedomTowardsTheNormal) {
  EXPECT_DOUBLE_EQ(student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t_975(4), 2.776);
  EXPECT_GT(student_t_975(30), 1.96);
  EXPECT_DOUBLE_EQ(student_t_975(1000), 1.96);
  EXPECT_THROW(student_t_975(0), Error);
}

}  // namespace
}  // namespace hdrl

#include "hdrl/experiment/statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "hdrl/error.hpp"

namespace hdrl {

double student_t_975(int degrees_of_freedom) {
  static constexpr std::array<double, 30> kQuantiles{
      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (degrees_of_freedom < 1) throw Error("a t quantile needs at least one degree of freedom");
  if (degrees_of_freedom > static_cast<int>(kQuantiles.size())) return 1.96;
  return kQuantiles[static_cast<std::size_t>(degrees_of_freedom - 1)];
}

Spread spread_of(std::span<const double> values) {
  if (values.empty()) throw Error("no values to summarise");
  Spread spread;
  spread.n = static_cast<int>(values.size());
  spread.mean = std::accumulate(values.begin(), values.end(), 0.0) / spread.n;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t middle = sorted.size() / 2;
  spread.median =
      sorted.size() % 2 == 1 ? sorted[middle] : 0.5 * (sorted[middle - 1] + sorted[middle]);
  if (spread.n < 2) return spread;
  double squares = 0.0;
  for (const double value : values) squares += (value - spread.mean) * (value - spread.mean);
  spread.sd = std::sqrt(squares / (spread.n - 1));
  const double half_width = student_t_975(spread.n - 1) * *spread.sd / std::sqrt(spread.n);
  spread.ci95_low = spread.mean - half_width;
  spread.ci95_high = spread.mean + half_width;
  return spread;
}

}  // namespace hdrl

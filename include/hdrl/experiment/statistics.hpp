#pragma once

// Spread of one quantity over an experiment's trials (seeds): mean, sample standard deviation,
// Student's t 95% confidence interval of the mean, and median.

#include <optional>
#include <span>

namespace hdrl {

struct Spread {
  int n = 0;
  double mean = 0.0;
  double median = 0.0;
  std::optional<double> sd;        // undefined for one value
  std::optional<double> ci95_low;  // mean -+ t(0.975, n - 1) * sd / sqrt(n)
  std::optional<double> ci95_high;

  friend bool operator==(const Spread&, const Spread&) = default;
};

// Throws hdrl::Error for no values.
Spread spread_of(std::span<const double> values);

// t(0.975, degrees_of_freedom): exact to three decimals up to 30, the normal 1.96 beyond.
double student_t_975(int degrees_of_freedom);

}  // namespace hdrl

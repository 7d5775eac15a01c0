#pragma once

// Mean of the last `window` values: the paper's moving average of returns.

#include <cstddef>
#include <deque>
#include <numeric>
#include <vector>

namespace hdrl {

// The paper reports returns as their mean over the last 20 episodes (docs/method.md §11). The one
// definition: `hdrl train`, `hdrl eval` and the experiments' aggregates all average over it.
inline constexpr std::size_t kAverageWindow = 20;

class MovingAverage {
 public:
  explicit MovingAverage(std::size_t window) : window_(window) {}
  // Continues from the values of another's values(), oldest first.
  MovingAverage(std::size_t window, const std::vector<double>& recent) : window_(window) {
    for (const double value : recent) add(value);
  }

  void add(double value) {
    values_.push_back(value);
    if (values_.size() > window_) values_.pop_front();
  }
  std::vector<double> values() const { return {values_.begin(), values_.end()}; }
  bool empty() const { return values_.empty(); }
  double mean() const {
    return values_.empty() ? 0.0
                           : std::accumulate(values_.begin(), values_.end(), 0.0) /
                                 static_cast<double>(values_.size());
  }

 private:
  std::size_t window_;
  std::deque<double> values_;
};

}  // namespace hdrl

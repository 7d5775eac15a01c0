#pragma once

// Mean of the last `window` values: the paper's 20-episode moving average of returns.

#include <deque>
#include <numeric>

namespace hdrl {

class MovingAverage {
 public:
  explicit MovingAverage(std::size_t window) : window_(window) {}

  void add(double value) {
    values_.push_back(value);
    if (values_.size() > window_) values_.pop_front();
  }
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

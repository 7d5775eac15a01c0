#pragma once

// The solve rule, the paper's chain protocol: a run is solved at the episode that brings to
// `count` the episodes that have returned at least `min_return` (in a row or not).

namespace hdrl {

struct SolveRule {
  double min_return = 0.0;
  long long count = 0;

  friend bool operator==(const SolveRule&, const SolveRule&) = default;
};

}  // namespace hdrl

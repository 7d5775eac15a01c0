#pragma once

// Encoded states kept beside a ReplayBuffer, slot for slot, for the pre-encoding optimisation
// (docs/method.md §5): slot i holds the [cos | sin] features of the s and s' stored in the buffer's
// slot i, so that training reads hypervectors instead of re-encoding observations. The price is
// memory: capacity x 2 states x width floats, which is why it grows only as the slots fill.

#include <span>
#include <vector>

#include "hdrl/hdc/types.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {

class FeatureStore {
 public:
  FeatureStore(int capacity, int width);

  int width() const { return width_; }

  // Slots are filled in the buffer's order: slot must be at most the number filled so far.
  void put(int slot, const Eigen::Ref<const Eigen::RowVectorXf>& features,
           const Eigen::Ref<const Eigen::RowVectorXf>& next_features);
  // out: resized to 2B x width, the s features of the B slots, then the s' features of the B
  // next_slots (a target over several steps bootstraps from a later transition's s').
  void gather(std::span<const int> slots, std::span<const int> next_slots, RowMatrix& out) const;

  // The filled slots; load() requires this store's capacity and width.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  Eigen::Map<const Eigen::RowVectorXf> row(int slot, int which) const;

  int capacity_;
  int width_;
  int filled_ = 0;
  std::vector<float> values_;  // filled_ x 2 x width: s, then s', per slot
};

}  // namespace hdrl

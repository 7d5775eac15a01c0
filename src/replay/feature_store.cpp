#include "hdrl/replay/feature_store.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hdrl/error.hpp"

namespace hdrl {

FeatureStore::FeatureStore(int capacity, int width) : capacity_(capacity), width_(width) {
  if (capacity <= 0 || width <= 0) {
    throw Error(fmt::format("feature store needs positive sizes, got capacity {}, width {}",
                            capacity, width));
  }
}

void FeatureStore::put(int slot, const Eigen::Ref<const Eigen::RowVectorXf>& features,
                       const Eigen::Ref<const Eigen::RowVectorXf>& next_features) {
  if (slot < 0 || slot > filled_ || slot >= capacity_ || features.size() != width_ ||
      next_features.size() != width_) {
    throw Error(
        fmt::format("feature store of {} slots ({} filled, width {}) cannot put slot {} "
                    "of widths {} and {}",
                    capacity_, filled_, width_, slot, features.size(), next_features.size()));
  }
  const auto slot_size = 2 * static_cast<std::size_t>(width_);
  if (slot == filled_) {
    // Doubling, capped at the capacity: amortised constant time without ever holding more than
    // the full buffer needs.
    const std::size_t needed = (static_cast<std::size_t>(slot) + 1) * slot_size;
    if (needed > values_.capacity()) {
      values_.reserve(std::min(std::max(needed, 2 * values_.capacity()),
                               static_cast<std::size_t>(capacity_) * slot_size));
    }
    values_.resize(needed);
    ++filled_;
  }
  float* destination = values_.data() + static_cast<std::size_t>(slot) * slot_size;
  Eigen::Map<Eigen::RowVectorXf>(destination, width_) = features;
  Eigen::Map<Eigen::RowVectorXf>(destination + width_, width_) = next_features;
}

Eigen::Map<const Eigen::RowVectorXf> FeatureStore::row(int slot, int which) const {
  const auto offset = (2 * static_cast<std::size_t>(slot) + static_cast<std::size_t>(which)) *
                      static_cast<std::size_t>(width_);
  return Eigen::Map<const Eigen::RowVectorXf>(values_.data() + offset, width_);
}

void FeatureStore::gather(std::span<const int> slots, std::span<const int> next_slots,
                          RowMatrix& out) const {
  const auto batch = static_cast<Eigen::Index>(slots.size());
  if (next_slots.size() != slots.size()) {
    throw Error(fmt::format("feature store gathers {} states but {} next states", slots.size(),
                            next_slots.size()));
  }
  const auto checked = [this](int slot) {
    if (slot < 0 || slot >= filled_) {
      throw Error(fmt::format("feature store holds {} slots, asked for slot {}", filled_, slot));
    }
    return slot;
  };
  out.resize(2 * batch, width_);
  for (Eigen::Index b = 0; b < batch; ++b) {
    const auto i = static_cast<std::size_t>(b);
    out.row(b) = row(checked(slots[i]), 0);
    out.row(batch + b) = row(checked(next_slots[i]), 1);
  }
}

void FeatureStore::save(ByteWriter& out) const {
  out.put(capacity_);
  out.put(width_);
  out.put(filled_);
  out.put_array(std::span<const float>(values_));
}

void FeatureStore::load(ByteReader& in) {
  in.expect(capacity_, "feature store capacity");
  in.expect(width_, "feature store width");
  const auto filled = in.get<int>("feature store slots");
  if (filled < 0 || filled > capacity_) {
    in.fail(fmt::format("feature store holds {} slots of {}", filled, capacity_));
  }
  values_.resize(static_cast<std::size_t>(filled) * 2 * static_cast<std::size_t>(width_));
  in.get_array_into(std::span<float>(values_), "feature store values");
  filled_ = filled;
}

}  // namespace hdrl

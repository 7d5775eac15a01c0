#pragma once

// A replay buffer's observations, one row a slot. While every row is one-hot (at most one entry
// whose bits are not those of +0, as DeepSea's cells are), a row is kept as that entry's column
// and value: 8 bytes instead of 4 n, a few megabytes where DeepSea-50's 2500-entry rows would
// take a gigabyte. The first row that is not one-hot turns the store dense for good, copying
// what it held; a store whose first row is not one-hot never holds the entries at all. Either
// way a row reads back bit for bit as it was set.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hdrl/hdc/types.hpp"

namespace hdrl {

// A one-hot row's entry; column -1: every entry is +0.
struct OneHotEntry {
  std::int32_t column;
  float value;
};
// The row's entry if at most one of its entries is not +0, bit for bit.
std::optional<OneHotEntry> one_hot_entry(std::span<const float> values);

class ObservationRows {
 public:
  ObservationRows(int rows, int width);

  void set(int row, std::span<const float> values);
  void copy_row(int row, Eigen::Ref<Eigen::RowVectorXf> out) const;
  float at(int row, int column) const;

  bool dense() const { return dense_; }
  // Dense from now on, as the first row that is not one-hot makes it (a reloaded buffer keeps the
  // layout it was saved with).
  void make_dense();
  // A row that was set, while the store is not dense.
  OneHotEntry entry(int row) const;
  // The bytes that the rows' storage holds (dense: as allocated, though only the pages of rows
  // set are touched).
  std::size_t bytes() const;

 private:
  int rows_;
  int width_;
  bool dense_ = false;
  std::vector<std::int32_t> hot_column_;  // per row; negative: every entry is +0, or never set
  std::vector<float> hot_value_;
  RowMatrix dense_rows_;  // rows x width, once dense
};

}  // namespace hdrl

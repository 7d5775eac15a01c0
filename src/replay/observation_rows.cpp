#include "hdrl/replay/observation_rows.hpp"

#include <bit>

namespace hdrl {
namespace {

constexpr std::int32_t kNoHotColumn = -1;  // a row set to all +0
constexpr std::int32_t kUnset = -2;

bool is_plus_zero(float value) { return std::bit_cast<std::uint32_t>(value) == 0; }

}  // namespace

std::optional<OneHotEntry> one_hot_entry(std::span<const float> values) {
  OneHotEntry entry{kNoHotColumn, 0.0F};
  for (std::size_t column = 0; column < values.size(); ++column) {
    if (is_plus_zero(values[column])) continue;
    if (entry.column != kNoHotColumn) return std::nullopt;
    entry = {static_cast<std::int32_t>(column), values[column]};
  }
  return entry;
}

ObservationRows::ObservationRows(int rows, int width) : rows_(rows), width_(width) {}

// The layout is chosen at the first row, so that a store that is dense from the start (every task
// but DeepSea) never touches the one-hot entries' memory.
void ObservationRows::set(int row, std::span<const float> values) {
  if (!dense_) {
    if (const auto hot = one_hot_entry(values)) {
      if (hot_column_.empty()) {
        hot_column_.assign(static_cast<std::size_t>(rows_), kUnset);
        hot_value_.assign(static_cast<std::size_t>(rows_), 0.0F);
      }
      const auto slot = static_cast<std::size_t>(row);
      hot_column_[slot] = hot->column;
      hot_value_[slot] = hot->value;
      return;
    }
    make_dense();
  }
  dense_rows_.row(row) = Eigen::Map<const Eigen::RowVectorXf>(values.data(), width_);
}

// Only the rows set so far are written: the others' pages stay untouched until a row is set
// there, so that storage a buffer never fills (an s' kept apart only at an episode's end) costs
// no memory.
void ObservationRows::make_dense() {
  if (dense_) return;
  dense_rows_.resize(rows_, width_);
  for (std::size_t row = 0; row < hot_column_.size(); ++row) {
    const std::int32_t hot = hot_column_[row];
    if (hot == kUnset) continue;
    const auto index = static_cast<Eigen::Index>(row);
    dense_rows_.row(index).setZero();
    if (hot != kNoHotColumn) dense_rows_(index, hot) = hot_value_[row];
  }
  hot_column_ = {};
  hot_value_ = {};
  dense_ = true;
}

void ObservationRows::copy_row(int row, Eigen::Ref<Eigen::RowVectorXf> out) const {
  if (dense_) {
    out = dense_rows_.row(row);
    return;
  }
  out.setZero();
  const auto slot = static_cast<std::size_t>(row);
  if (hot_column_[slot] >= 0) out(hot_column_[slot]) = hot_value_[slot];
}

OneHotEntry ObservationRows::entry(int row) const {
  const auto slot = static_cast<std::size_t>(row);
  return {hot_column_[slot], hot_value_[slot]};
}

float ObservationRows::at(int row, int column) const {
  if (dense_) return dense_rows_(row, column);
  const auto slot = static_cast<std::size_t>(row);
  return hot_column_[slot] == column ? hot_value_[slot] : 0.0F;
}

std::size_t ObservationRows::bytes() const {
  if (dense_) return static_cast<std::size_t>(dense_rows_.size()) * sizeof(float);
  return hot_column_.size() * (sizeof(std::int32_t) + sizeof(float));
}

}  // namespace hdrl

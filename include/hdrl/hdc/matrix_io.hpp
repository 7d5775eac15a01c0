#pragma once

// Eigen matrices in a checkpoint: rows, columns, then the values in storage order. A matrix is
// read into one of the shape it must have, so a model of another size is refused by name.

#include <cstdint>
#include <span>
#include <string_view>

#include "hdrl/hdc/types.hpp"
#include "hdrl/serialization.hpp"

namespace hdrl {

template <typename Derived>
void put_matrix(ByteWriter& out, const Eigen::PlainObjectBase<Derived>& matrix) {
  out.put<std::int64_t>(matrix.rows());
  out.put<std::int64_t>(matrix.cols());
  out.put_array(std::span<const float>(matrix.data(), static_cast<std::size_t>(matrix.size())));
}

template <typename Derived>
void get_matrix_into(ByteReader& in, Eigen::PlainObjectBase<Derived>& matrix,
                     std::string_view field) {
  const auto rows = in.get<std::int64_t>(field);
  const auto columns = in.get<std::int64_t>(field);
  if (rows != matrix.rows() || columns != matrix.cols()) {
    in.fail(fmt::format("{} is {} x {} where {} x {} is expected", field, rows, columns,
                        matrix.rows(), matrix.cols()));
  }
  in.get_array_into(std::span<float>(matrix.data(), static_cast<std::size_t>(matrix.size())),
                    field);
}

}  // namespace hdrl

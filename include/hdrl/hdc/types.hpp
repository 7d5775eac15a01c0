#pragma once

#include <Eigen/Core>

namespace hdrl {

// Row-major so that one state, one encoded hypervector or one (sub-model, action) row of the
// model is contiguous: the layout of a minibatch and of the model's rows.
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXf;

}  // namespace hdrl

// The first layer on one-hot rows against the dense product it stands in for.

#include "one_hot_layer.hpp"

#include <ATen/ATen.h>
#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace hdrl {
namespace {

// Three networks' layer 40 -> 30 on a minibatch of 64 rows whose columns repeat, as a DeepSea
// minibatch's cells do.
constexpr std::int64_t kNetworks = 3;
constexpr std::int64_t kInputs = 40;
constexpr std::int64_t kOutputs = 30;
constexpr std::int64_t kBatch = 64;
constexpr std::int64_t kDrawnColumns = 10;

struct Layer {
  at::Tensor weights;  // [k, n, h]
  at::Tensor biases;   // [k, 1, h]
};

Layer random_layer() {
  at::Generator generator = at::detail::createCPUGenerator(7);
  return {.weights = at::randn({kNetworks, kInputs, kOutputs}, generator).requires_grad_(true),
          .biases = at::randn({kNetworks, 1, kOutputs}, generator).requires_grad_(true)};
}

struct Entries {
  std::vector<std::int64_t> columns;
  std::vector<float> values;
};

// The first and the last column, two rows of zeros (-1), and columns drawn from the first 10, so
// that most repeat; every value is 1, and 0 in the rows of zeros.
Entries minibatch_of_ones() {
  Entries entries{.columns = {0, kInputs - 1, -1, -1}, .values = {1, 1, 0, 0}};
  at::Generator generator = at::detail::createCPUGenerator(11);
  const at::Tensor drawn = at::randint(kDrawnColumns, {kBatch - 4}, generator, at::kLong);
  for (std::int64_t i = 0; i < drawn.numel(); ++i) {
    entries.columns.push_back(drawn[i].item<std::int64_t>());
    entries.values.push_back(1);
  }
  return entries;
}

// The dense rows [B, n] that the entries describe.
at::Tensor dense_rows(const Entries& entries) {
  at::Tensor rows = at::zeros({static_cast<std::int64_t>(entries.columns.size()), kInputs});
  for (std::size_t row = 0; row < entries.columns.size(); ++row) {
    const std::int64_t column = entries.columns[row];
    if (column >= 0) rows[static_cast<std::int64_t>(row)][column] = entries.values[row];
  }
  return rows;
}

at::Tensor dense_layer(const Layer& layer, const Entries& entries) {
  const at::Tensor rows = dense_rows(entries);
  return at::baddbmm(layer.biases, rows.expand({kNetworks, rows.size(0), kInputs}), layer.weights);
}

at::Tensor gathered_layer(const Layer& layer, const Entries& entries) {
  return one_hot_layer(layer.weights, layer.biases, at::tensor(entries.columns),
                       at::tensor(entries.values));
}

// The gradient of a loss that weighs every output differently, so that a repeated column's
// gradient is a sum of distinct terms.
at::Tensor weights_gradient_of(const Layer& layer, const at::Tensor& outputs) {
  layer.weights.mutable_grad() = at::Tensor();
  const at::Tensor weighting = at::arange(outputs.numel(), at::kFloat).view(outputs.sizes()).sin();
  (outputs * weighting).sum().backward();
  return layer.weights.grad().clone();
}

TEST(OneHotLayer, GivesTheDenseProductBitForBitOnRowsOfOnesAndZeros) {
  const Layer layer = random_layer();
  const Entries entries = minibatch_of_ones();
  const at::Tensor gathered = gathered_layer(layer, entries);
  const at::Tensor dense = dense_layer(layer, entries);
  ASSERT_EQ(gathered.sizes(), dense.sizes());
  EXPECT_TRUE(at::equal(gathered, dense));
}

// A repeated column's gradient is a sum, which the gathers' backward adds in the minibatch's
// order and the matrix product in an order of its own: the same up to rounding.
TEST(OneHotLayer, PutsTheDenseProductsGradientOnTheRowsItGathersAndNoneOnTheOthers) {
  const Layer layer = random_layer();
  const Entries entries = minibatch_of_ones();
  const at::Tensor from_gathers = weights_gradient_of(layer, gathered_layer(layer, entries));
  const at::Tensor from_product = weights_gradient_of(layer, dense_layer(layer, entries));
  EXPECT_TRUE(at::allclose(from_gathers, from_product, 1e-5, 1e-5));
  const std::int64_t untouched = kInputs - 1 - kDrawnColumns;  // columns 10 to n - 2
  EXPECT_TRUE(at::equal(from_gathers.narrow(1, kDrawnColumns, untouched),
                        at::zeros({kNetworks, untouched, kOutputs})));
  EXPECT_FALSE(at::equal(from_gathers.select(1, kInputs - 1), at::zeros({kNetworks, kOutputs})));
}

TEST(OneHotLayer, ScalesTheGatheredRowByTheEntrysValue) {
  const Layer layer = random_layer();
  Entries entries = minibatch_of_ones();
  for (std::size_t row = 0; row < entries.values.size(); ++row) {
    entries.values[row] *= 3.0F * std::sin(static_cast<float>(row));
  }
  EXPECT_TRUE(
      at::allclose(gathered_layer(layer, entries), dense_layer(layer, entries), 1e-6, 1e-6));
}

}  // namespace
}  // namespace hdrl

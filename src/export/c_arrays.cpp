#include "c_arrays.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "hdrl/error.hpp"

namespace hdrl::c_export {
namespace {

// Eight values a line. Floats in their shortest round-trip form, with a decimal point kept
// ("110.f", not the integer "110f" C would refuse).
template <typename Value>
std::string c_values(std::span<const Value> values) {
  std::string text;
  for (std::size_t n = 0; n < values.size(); ++n) {
    text += n % 8 == 0 ? "\n  " : " ";
    if constexpr (std::is_floating_point_v<Value>) {
      text += fmt::format("{:#}f,", values[n]);
    } else {
      text += fmt::format("{},", values[n]);
    }
  }
  return text;
}

template <typename Value>
std::string c_array(const char* type, const std::string& name, std::span<const Value> values) {
  return fmt::format("static const {} {}[{}] = {{{}\n}};\n", type, name, values.size(),
                     c_values(values));
}

}  // namespace

void require_finite_values(std::span<const float> values, const char* what) {
  if (!std::ranges::all_of(values, [](float v) { return std::isfinite(v); })) {
    throw Error(fmt::format("the agent's {} holds a value that is not finite", what));
  }
}

std::string float_array(const std::string& name, std::span<const float> values) {
  return c_array("float", name, values);
}

std::string int_array(const std::string& name, std::span<const int> values) {
  return c_array("int", name, values);
}

std::string weight_arrays(const std::vector<std::span<const float>>& rows,
                          ExportPrecision precision) {
  if (precision == ExportPrecision::f32) {
    std::vector<float> all;
    for (const auto row : rows) all.insert(all.end(), row.begin(), row.end());
    return float_array("weights", all);
  }
  std::vector<float> scales;
  std::vector<int> quantised;
  for (const auto row : rows) {
    float largest = 0.0F;
    for (const float w : row) largest = std::max(largest, std::abs(w));
    const float scale = largest > 0 ? largest / 127.0F : 1.0F;
    scales.push_back(scale);
    for (const float w : row) quantised.push_back(static_cast<int>(std::lround(w / scale)));
  }
  return float_array("row_scale", scales) +
         c_array("signed char", "weights", std::span<const int>(quantised));
}

std::string weight_term(const std::string& index, ExportPrecision precision) {
  return precision == ExportPrecision::f32 ? fmt::format("weights[{}]", index)
                                           : fmt::format("(float)weights[{}]", index);
}

std::string scaled_sum(const std::string& sum, const std::string& row, ExportPrecision precision) {
  return precision == ExportPrecision::f32 ? sum : fmt::format("row_scale[{}] * {}", row, sum);
}

}  // namespace hdrl::c_export

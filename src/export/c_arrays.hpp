#pragma once

// C99 text for the arrays of an exported policy: values printed so that C reads back the same
// floats, and weight rows stored as float or as int8 with one scale per row.

#include <span>
#include <string>
#include <vector>

#include "hdrl/export/c_policy.hpp"

namespace hdrl::c_export {

// Throws hdrl::Error unless every value is finite: C has no literal for NaN or infinity, and a
// policy with one would act on garbage. `what` names the part: "the agent's WHAT holds ...".
void require_finite_values(std::span<const float> values, const char* what);

// `static const float NAME[N] = {...};` holding exactly these floats.
std::string float_array(const std::string& name, std::span<const float> values);

// `static const int NAME[N] = {...};`
std::string int_array(const std::string& name, std::span<const int> values);

// The rows, one after another, as `weights`; for int8 each row is round(w / scale) with
// scale = max |w| / 127, so that its largest entry keeps 7 bits, and the scales are
// `row_scale`.
std::string weight_arrays(const std::vector<std::span<const float>>& rows,
                          ExportPrecision precision);

// A C expression for the dot product accumulated by a loop: the float or int8 weight at `index`.
std::string weight_term(const std::string& index, ExportPrecision precision);

// `sum` as the C code should finish it for row `row`: unchanged, or times its int8 scale.
std::string scaled_sum(const std::string& sum, const std::string& row, ExportPrecision precision);

}  // namespace hdrl::c_export

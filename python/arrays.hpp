#pragma once

// Observations between numpy and the library: an array that is already contiguous float32 is
// read in place, anything else array-like is converted once; an observation going out becomes
// the owner of its vector, so that nothing is copied either way.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>

#include "hdrl/env.hpp"

namespace hdrl::python {

using FloatArray = pybind11::array_t<float, pybind11::array::c_style | pybind11::array::forcecast>;

// The values of a one-dimensional array; throws hdrl::Error naming the shape of any other.
// The span lives as long as `array` does.
std::span<const float> observation_values(const FloatArray& array);

// An observation returned by an environment written in Python: converted and copied, since
// such an environment may hand out the same buffer at every step. Throws pybind11::type_error
// for something that is not an array of numbers.
Observation observation_from(pybind11::handle value);

pybind11::array_t<float> to_array(Observation&& values);

}  // namespace hdrl::python

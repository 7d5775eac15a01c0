#include "arrays.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <vector>

#include "hdrl/error.hpp"

namespace py = pybind11;

namespace hdrl::python {

std::span<const float> observation_values(const FloatArray& array) {
  if (array.ndim() != 1) {
    const std::vector<py::ssize_t> shape(array.shape(), array.shape() + array.ndim());
    throw Error(fmt::format("an observation is a one-dimensional array, not one of shape ({})",
                            fmt::join(shape, ", ")));
  }
  return {array.data(), static_cast<std::size_t>(array.size())};
}

Observation observation_from(py::handle value) {
  const FloatArray array = FloatArray::ensure(value);
  if (!array) {
    PyErr_Clear();
    throw py::type_error(
        fmt::format("the environment's observation (a {}) is not an array of numbers",
                    Py_TYPE(value.ptr())->tp_name));
  }
  const std::span<const float> values = observation_values(array);
  return {values.begin(), values.end()};
}

py::array_t<float> to_array(Observation&& values) {
  auto* owned = new Observation(std::move(values));
  const py::capsule owner(owned, [](void* vector) { delete static_cast<Observation*>(vector); });
  return py::array_t<float>(static_cast<py::ssize_t>(owned->size()), owned->data(), owner);
}

}  // namespace hdrl::python

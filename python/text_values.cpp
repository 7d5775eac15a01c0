#include "text_values.hpp"

#include <fmt/format.h>

namespace py = pybind11;

namespace hdrl::python {

std::string as_text(py::handle value, std::string_view key) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string joined;
    const char* separator = "";
    for (const py::handle item : value) {
      joined += separator + as_text(item, key);
      separator = ",";
    }
    return joined;
  }
  if (PyNumber_Check(value.ptr()) != 0) return py::str(value).cast<std::string>();
  throw py::type_error(fmt::format("'{}' takes a number, True or False, a string or a list, not {}",
                                   key, Py_TYPE(value.ptr())->tp_name));
}

}  // namespace hdrl::python

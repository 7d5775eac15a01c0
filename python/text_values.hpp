#pragma once

// Keyword arguments as the text that --set and --env-opt take, so that a value given from Python
// is read, checked and refused exactly as the same value on the command line.

#include <pybind11/pybind11.h>

#include <string>
#include <string_view>

namespace hdrl::python {

// True and False as "true" and "false", a string as it is, a number as Python writes it (which
// reads back to the same double), a list or tuple as its items joined by commas ("128,256").
// Throws pybind11::type_error, naming `key`, for any other type.
std::string as_text(pybind11::handle value, std::string_view key);

}  // namespace hdrl::python

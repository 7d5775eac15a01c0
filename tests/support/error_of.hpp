#pragma once

// The message of the hdrl::Error that `action` throws, or "no error": bad-input tests assert on
// what the user would read.

#include <functional>
#include <string>

#include "hdrl/error.hpp"

namespace hdrl::testing {

inline std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace hdrl::testing

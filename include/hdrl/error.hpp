#pragma once

#include <stdexcept>
#include <string>

namespace hdrl {

// Every problem a user can cause (bad config, bad input file, bad argument) is reported by
// throwing hdrl::Error with one line that names it; the command line prints it and exits non-zero.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace hdrl

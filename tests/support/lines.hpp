#pragma once

// A text (a command's output, a CSV file) as its lines, without the line ends.

#include <sstream>
#include <string>
#include <vector>

namespace hdrl::testing {

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace hdrl::testing

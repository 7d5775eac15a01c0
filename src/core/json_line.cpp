#include "hdrl/json_line.hpp"

#include <fmt/format.h>

#include <string_view>

#include "hdrl/error.hpp"

namespace hdrl {

nlohmann::json parse_json_line(const std::string& line) {
  try {
    return nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    // Not only parse_error: a number beyond double's range (2E399) is an out_of_range.
    // nlohmann prefixes its messages with "[json.exception.parse_error.101] ".
    const std::string_view message = e.what();
    const auto bracket = message.find("] ");
    throw Error(fmt::format("malformed JSON: {}", bracket == std::string_view::npos
                                                      ? message
                                                      : message.substr(bracket + 2)));
  }
}

}  // namespace hdrl

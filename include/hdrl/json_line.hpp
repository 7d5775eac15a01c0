#pragma once

// One line of a JSON-lines stream (rollout scripts, `hdrl act`'s observations).

#include <nlohmann/json.hpp>
#include <string>

namespace hdrl {

// Throws hdrl::Error("malformed JSON: ...") with nlohmann's description of where it fails.
nlohmann::json parse_json_line(const std::string& line);

}  // namespace hdrl

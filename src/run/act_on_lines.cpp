#include "hdrl/run/act_on_lines.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "hdrl/error.hpp"
#include "hdrl/json_line.hpp"

namespace hdrl {
namespace {

std::vector<float> read_observation(const nlohmann::json& values, std::size_t observation_size) {
  if (!values.is_array()) throw Error("an observation must be a JSON array of numbers");
  if (values.size() != observation_size) {
    throw Error(fmt::format("the observation has {} values, the agent takes {}", values.size(),
                            observation_size));
  }
  std::vector<float> observation;
  observation.reserve(values.size());
  for (const auto& value : values) {
    if (!value.is_number()) throw Error(fmt::format("{} is not a number", value.dump()));
    observation.push_back(value.get<float>());
  }
  return observation;
}

}  // namespace

void act_on_lines(Agent& policy, std::size_t observation_size, std::istream& in,
                  std::ostream& out) {
  std::string line;
  for (long long line_number = 1; std::getline(in, line); ++line_number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    int action = 0;
    try {
      action = policy.act(read_observation(parse_json_line(line), observation_size));
    } catch (const Error& e) {
      throw Error(fmt::format("line {}: {}", line_number, e.what()));
    }
    out << action << '\n' << std::flush;
  }
}

}  // namespace hdrl

#pragma once

// Reading the recorded Gymnasium trajectories in tests/data/golden (see its README.md).

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/test_names.hpp"
#include "hdrl/env.hpp"

namespace hdrl::golden {

inline std::string path(const std::string& file) {
  return std::string(HDRL_TEST_DATA_DIR) + "/golden/" + file;
}

// One JSON object per episode, in file order.
inline std::vector<nlohmann::json> read_episodes(const std::string& file) {
  std::ifstream in(path(file));
  EXPECT_TRUE(in) << "cannot open " << path(file);
  std::vector<nlohmann::json> episodes;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) episodes.push_back(nlohmann::json::parse(line));
  }
  return episodes;
}

// Gymnasium's make() keyword arguments and the attributes set on env.unwrapped both map onto
// hdrl's environment options, under the same names.
inline EnvOptions options_of(const nlohmann::json& episode) {
  EnvOptions options;
  for (const char* group : {"make_kwargs", "attrs"}) {
    for (const auto& [key, value] : episode.at(group).items()) {
      options[key] = value.is_string() ? value.get<std::string>() : value.dump();
    }
  }
  return options;
}

// "cartpole_setstate.jsonl" -> "CartpoleSetstate", for tests parameterised by file.
inline std::string test_name(const ::testing::TestParamInfo<const char*>& file) {
  const std::string name = file.param;
  return testing::camel_case(name.substr(0, name.find('.')));
}

}  // namespace hdrl::golden

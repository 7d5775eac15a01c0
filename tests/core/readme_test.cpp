// The README's tables must keep up with the code they describe.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hdrl/config.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/experiment/experiment_spec.hpp"

namespace hdrl {
namespace {

std::string readme() {
  std::ifstream in(std::filesystem::path(HDRL_SOURCE_DIR) / "README.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Readme, DocumentsEveryConfigKey) {
  const std::string text = readme();
  ASSERT_FALSE(text.empty());
  for (const auto& key : config_keys()) {
    EXPECT_NE(text.find(fmt::format("`{}`", key.name)), std::string::npos) << key.name;
  }
}

TEST(Readme, ListsEveryRegisteredEnvironment) {
  const std::string text = readme();
  for (const auto& env : registered_envs()) {
    EXPECT_NE(text.find(fmt::format("`{}`", env.name)), std::string::npos) << env.name;
  }
}

TEST(Readme, NamesEveryExperiment) {
  const std::string text = readme();
  for (const auto& name :
       experiment_names(std::filesystem::path(HDRL_SOURCE_DIR) / "experiments")) {
    EXPECT_NE(text.find(fmt::format("`{}`", name)), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace hdrl

// Agents and environments never see each other: only the run layer and the command line know
// both, so an agent can be trained on any environment and an environment tested without agents.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hdrl {
namespace {

namespace fs = std::filesystem;

TEST(AgentLayer, IncludesNoEnvironmentHeaderAndLinksNoEnvironmentLibrary) {
  const fs::path root(HDRL_SOURCE_DIR);
  int files = 0;
  for (const fs::path& folder : {root / "include" / "hdrl" / "agents", root / "src" / "agents"}) {
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      EXPECT_EQ(text.str().find("hdrl/envs/"), std::string::npos) << entry.path();
      EXPECT_EQ(text.str().find("hdrl_envs"), std::string::npos) << entry.path();
      ++files;
    }
  }
  EXPECT_GT(files, 10) << "the agents' folders were not found under " << root;
}

}  // namespace
}  // namespace hdrl

// docs/method.md is the repository's own account of the method: its key table must keep up with
// the config, and the sources must cite it (or the paper), not a document the repository lacks.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "hdrl/config.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string lowercase(std::string text) {
  std::ranges::transform(text, text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

TEST(MethodDocument, GivesEveryConfigKeyItsDefaultForEachAlgorithmAndItsProvenance) {
  const std::string text = read(fs::path(HDRL_SOURCE_DIR) / "docs" / "method.md");
  ASSERT_FALSE(text.empty());
  for (const auto& key : config_keys()) {
    const auto row = text.find(fmt::format("\n| `{}` |", key.name));
    ASSERT_NE(row, std::string::npos) << key.name;
    const auto end = text.find('\n', row + 1);
    const std::string_view line = std::string_view(text).substr(row + 1, end - row - 1);
    // key, meaning, six algorithms, provenance: nine cells.
    EXPECT_EQ(std::ranges::count(line, '|'), 10) << line;
  }
}

TEST(MethodDocument, IsWhatTheSourcesCiteInsteadOfASpecificationOutsideTheRepository) {
  // Assembled from parts so that this file does not match itself.
  const std::array<std::string, 4> outside_citations{
      std::string("spec") + " section", std::string("spec") + ", section",
      std::string("algorithms") + " spec", std::string("../") + "spec/"};
  const fs::path root(HDRL_SOURCE_DIR);
  for (const char* folder :
       {"include", "src", "tests", "experiments", "scripts", "examples", "bench", "docs"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string path = entry.path().string();
      // Results and recorded data hold numbers, not citations (data folders keep READMEs).
      const bool data = path.find("/docs/results/") != std::string::npos ||
                        (path.find("/tests/data/") != std::string::npos && !path.ends_with(".md"));
      if (!entry.is_regular_file() || data) continue;
      const std::string text = lowercase(read(path));
      for (const auto& citation : outside_citations) {
        EXPECT_EQ(text.find(citation), std::string::npos) << path << " cites '" << citation << "'";
      }
    }
  }
  const std::string readme = lowercase(read(root / "README.md"));
  for (const auto& citation : outside_citations) {
    EXPECT_EQ(readme.find(citation), std::string::npos) << "README.md cites '" << citation << "'";
  }
}

}  // namespace
}  // namespace hdrl

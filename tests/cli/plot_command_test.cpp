#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::run_hdrl;

class PlotCommand : public testing::ScratchDirectoryTest {
 protected:
  // A short CartPole run of hdrl train in the directory `name`.
  void train(const std::string& name, const std::string& algo) const {
    const auto result =
        run_hdrl("train --algo " + algo +
                 " --env CartPole-v1 --episodes 30 --seed 0 --set dim=200 --out " + out(name));
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  // An experiment's layout, its trials copied from runs: trials/default/ALGO/ENV/seed-S.
  void lay_out_experiment(const std::string& name, const std::string& run, int seeds) const {
    for (int seed = 0; seed < seeds; ++seed) {
      const fs::path trial = dir_ / name / "trials" / "default" / "bqhd" / "CartPole-v1" /
                             ("seed-" + std::to_string(seed));
      fs::create_directories(trial);
      fs::copy_file(dir_ / run / "episodes.csv", trial / "episodes.csv");
    }
  }
  static bool is_png(const std::string& bytes) { return bytes.starts_with("\x89PNG\r\n\x1a\n"); }
};

TEST_F(PlotCommand, DrawsRunsAndAnExperimentSideBySideInOnePng) {
  train("bqhd", "bqhd");
  train("qhd", "qhd");
  lay_out_experiment("experiment", "bqhd", 2);
  const auto result = run_hdrl("plot " + out("bqhd") + " " + out("qhd") + " " + out("experiment") +
                               " --out " + out("pictures/curves.png"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string picture = read(dir_ / "pictures" / "curves.png");
  EXPECT_TRUE(is_png(picture));
  EXPECT_GT(picture.size(), 10'000U);
}

TEST_F(PlotCommand, DrawsEachRunItIsGiven) {
  train("bqhd", "bqhd");
  train("qhd", "qhd");
  ASSERT_EQ(run_hdrl("plot " + out("bqhd") + " --out " + out("one.png")).exit_code, 0);
  ASSERT_EQ(
      run_hdrl("plot " + out("bqhd") + " " + out("qhd") + " --out " + out("two.png")).exit_code, 0);
  EXPECT_NE(read(dir_ / "one.png"), read(dir_ / "two.png"));
}

TEST_F(PlotCommand, RefusesADirectoryThatHoldsNeitherARunNorAnExperiment) {
  fs::create_directories(dir_ / "empty");
  const auto result = run_hdrl("plot " + out("empty") + " --out " + out("x.png"));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr(out("empty") + " holds neither a run"));
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(PlotCommand, RefusesAPictureThatIsNotAPng) {
  train("bqhd", "bqhd");
  const auto result = run_hdrl("plot " + out("bqhd") + " --out " + out("x.jpg"));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("ending in .png"));
}

TEST_F(PlotCommand, NamesAnEpisodesFileWithoutReturns) {
  fs::create_directories(dir_ / "odd");
  write_file("odd/episodes.csv", "episode,length\n1,10\n");
  const auto result = run_hdrl("plot " + out("odd") + " --out " + out("x.png"));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("no numeric 'return' column"));
}

}  // namespace
}  // namespace hdrl

#include "hdrl/experiment/experiment_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kExperiments = fs::path(HDRL_SOURCE_DIR) / "experiments";

TEST(Experiments, EveryFileInTheRepositoryLoadsAtFullAndQuickSize) {
  const auto names = experiment_names(kExperiments);
  EXPECT_THAT(names, ::testing::IsSupersetOf(
                         {"cartpole", "chain", "fig8a", "fig8b", "fig9", "table1", "table2"}));
  for (const auto& name : names) {
    for (const bool quick : {false, true}) {
      SCOPED_TRACE(name + (quick ? " quick" : ""));
      const ExperimentSpec spec = load_experiment(kExperiments, name, quick);
      EXPECT_FALSE(spec.trials().empty());
      EXPECT_FALSE(spec.plots.empty());
      if (!quick) {
        EXPECT_GE(spec.seeds, 5) << "the paper's claims need five or more seeds";
      }
    }
  }
}

TEST(Experiments, CartPoleRunsAllSixAlgorithmsForFourHundredEpisodes) {
  const ExperimentSpec spec = load_experiment(kExperiments, "cartpole", false);
  EXPECT_EQ(spec.trials().size(), (6U + 2U) * 5U);  // the zoo variant: DDQN and BDQN again
  EXPECT_EQ(spec.episodes, 400);
  const ExperimentSpec quick = load_experiment(kExperiments, "cartpole", true);
  EXPECT_EQ(quick.trials().size(), (6U + 2U) * 2U);
  EXPECT_EQ(quick.algos, spec.algos);
}

TEST(Experiments, ChainCoversTenLengthsWithThePapersStoppingRule) {
  const ExperimentSpec spec = load_experiment(kExperiments, "chain", false);
  EXPECT_EQ(spec.envs.size(), 10U);
  EXPECT_EQ(spec.envs.back(), "Chain-100");
  ASSERT_TRUE(spec.solve.has_value());
  EXPECT_DOUBLE_EQ(spec.solve->min_return, 10.0);
  EXPECT_EQ(spec.solve->count, 50);
  EXPECT_EQ(spec.episodes, 2000);
  const Trial trial = spec.trials().front();
  EXPECT_THAT(trial.train_arguments(),
              ::testing::IsSupersetOf({"--solve-return", "10", "--solve-count", "50"}));
}

Trial bqhd_on_cartpole(const std::string& variant, std::uint64_t seed) {
  Trial trial;
  trial.variant = variant;
  trial.algo = "bqhd";
  trial.env = "CartPole-long";
  trial.seed = seed;
  return trial;
}

TEST(Trial, LivesInADirectoryPerVariantAlgorithmEnvironmentAndSeed) {
  const Trial trial = bqhd_on_cartpole("p=0.5", 3);
  EXPECT_EQ(trial.directory(), fs::path("trials/p=0.5/bqhd/CartPole-long/seed-3"));
}

TEST(Trial, PassesItsVariantsOverridesToTrain) {
  Trial trial = bqhd_on_cartpole("D=1000", 1);
  trial.sets = {"dim=1000"};
  trial.episodes = 200;
  EXPECT_EQ(trial.train_arguments(),
            (std::vector<std::string>{"train", "--algo", "bqhd", "--env", "CartPole-long", "--seed",
                                      "1", "--episodes", "200", "--set", "dim=1000"}));
}

TEST(Trials, RunTheSeedsFromTheFirstSeedOn) {
  ExperimentSpec spec = load_experiment(kExperiments, "fig8a", false);
  spec.first_seed = 100;
  std::set<std::uint64_t> seeds;
  for (const Trial& trial : spec.trials()) seeds.insert(trial.seed);
  EXPECT_EQ(seeds, (std::set<std::uint64_t>{100, 101, 102, 103, 104}));
}

class ExperimentFile : public testing::ScratchDirectoryTest {};

TEST_F(ExperimentFile, GivesEveryTrialItsSetBeforeItsVariantsSet) {
  write_file("fixed.toml",
             "set = [\"prior_unit=element\"]\nalgos = [\"bqhd\"]\nenvs = [\"Chain-10\"]\n"
             "episodes = 5\nseeds = 1\n[[variants]]\nname = \"wide\"\n"
             "set = [\"obs_scale=0.1\"]\n");
  const std::vector<Trial> trials = load_experiment(dir_, "fixed", false).trials();
  ASSERT_EQ(trials.size(), 1U);
  EXPECT_EQ(trials[0].sets, (std::vector<std::string>{"prior_unit=element", "obs_scale=0.1"}));
}

TEST_F(ExperimentFile, PutsEachTasksConfigFileIntoItsTrialsArgumentsBeforeTheSets) {
  fs::create_directories(dir_ / "zoo");
  write_file("zoo/Chain.toml", "learning_rate = 0.002\n[ddqn]\nepsilon_min = 0.04\n");
  write_file("zoo/CartPole-v1.toml", "hidden_sizes = [256, 256]\n");
  write_file("tuned.toml",
             "algos = [\"ddqn\", \"bdqn\"]\nenvs = [\"Chain-20\", \"CartPole-v1\"]\n"
             "episodes = 5\nseeds = 1\nset = [\"gamma=0.9\"]\n[[variants]]\nname = \"zoo\"\n"
             "config = \"zoo/{task}.toml\"\n");
  const std::vector<Trial> trials = load_experiment(dir_, "tuned", false).trials();
  ASSERT_EQ(trials.size(), 4U);
  // ddqn on Chain-20 and CartPole-v1, then bdqn on both, without the [ddqn] table.
  EXPECT_EQ(trials[0].sets,
            (std::vector<std::string>{"epsilon_min=0.04", "learning_rate=0.002", "gamma=0.9"}));
  EXPECT_EQ(trials[1].sets, (std::vector<std::string>{"hidden_sizes=256,256", "gamma=0.9"}));
  EXPECT_EQ(trials[2].sets, (std::vector<std::string>{"learning_rate=0.002", "gamma=0.9"}));
  // Read back as hdrl train reads its --set, the assignments give what the file gives.
  Config from_file = preset_for("ddqn");
  apply_toml_file(from_file, dir_ / "zoo" / "Chain.toml",
                  {.selected = "ddqn", .known = all_algorithms()});
  Config from_sets = preset_for("ddqn");
  for (const auto& assignment : trials[0].sets) apply_assignment(from_sets, assignment);
  from_sets.gamma = from_file.gamma;
  EXPECT_EQ(from_sets, from_file);
}

TEST_F(ExperimentFile, PassesItsEvaluationPlanToEveryTrial) {
  write_file("evaluated.toml",
             "algos = [\"ddqn\"]\nenvs = [\"CartPole-v1\"]\nsteps = 900\nseeds = 1\n"
             "evaluation = { every = 300, episodes = 20 }\n");
  const std::vector<Trial> trials = load_experiment(dir_, "evaluated", false).trials();
  ASSERT_EQ(trials.size(), 1U);
  EXPECT_THAT(trials[0].train_arguments(),
              ::testing::IsSupersetOf({"--eval-every", "300", "--eval-episodes", "20"}));
  write_file("half.toml",
             "algos = [\"ddqn\"]\nenvs = [\"CartPole-v1\"]\nsteps = 900\n"
             "evaluation = { every = 300 }\n");
  EXPECT_THAT(testing::error_of([&] { load_experiment(dir_, "half", false); }),
              HasSubstr("'evaluation' needs 'every' (steps) and 'episodes'"));
}

TEST_F(ExperimentFile, NamesAVariantsMissingConfigFile) {
  write_file("tuned.toml",
             "algos = [\"ddqn\"]\nenvs = [\"Chain-20\"]\nepisodes = 5\n[[variants]]\n"
             "name = \"zoo\"\nconfig = \"zoo/{task}.toml\"\n");
  EXPECT_THAT(testing::error_of([&] { load_experiment(dir_, "tuned", false); }),
              HasSubstr("zoo/Chain.toml' does not exist"));
}

TEST(KeepOnly, KeepsTheNamedAlgorithmsAndEnvironmentsInTheExperimentsOrder) {
  ExperimentSpec spec = load_experiment(kExperiments, "chain", false);
  keep_only(spec, {"bqhd", "qhd"}, {"Chain-30", "Chain-10"});
  EXPECT_EQ(spec.algos, (std::vector<std::string>{"qhd", "bqhd"}));
  EXPECT_EQ(spec.envs, (std::vector<std::string>{"Chain-10", "Chain-30"}));
  EXPECT_EQ(spec.trials().size(), 2U * 2U * 5U);
}

TEST(KeepOnly, AnEmptyListKeepsEverything) {
  ExperimentSpec spec = load_experiment(kExperiments, "chain", false);
  const ExperimentSpec whole = spec;
  keep_only(spec, {}, {"Chain-100"});
  EXPECT_EQ(spec.algos, whole.algos);
  EXPECT_EQ(spec.envs, (std::vector<std::string>{"Chain-100"}));
}

TEST(KeepOnly, KeepsTheNamedVariantsAlone) {
  ExperimentSpec spec = load_experiment(kExperiments, "table2", false);
  keep_only(spec, {}, {}, {"zoo"});
  ASSERT_EQ(spec.variants.size(), 1U);
  EXPECT_EQ(spec.variants.front().name, "zoo");
  const std::vector<Trial> trials = spec.trials();
  EXPECT_EQ(trials.size(), 2U * 3U * 5U);  // zoo's DDQN and BDQN on table2's three tasks
  EXPECT_TRUE(std::all_of(trials.begin(), trials.end(),
                          [](const Trial& trial) { return trial.variant == "zoo"; }));
}

TEST(KeepOnly, RejectsANameTheExperimentDoesNotHave) {
  ExperimentSpec spec = load_experiment(kExperiments, "fig8a", false);
  EXPECT_THAT([&] { keep_only(spec, {"ddqn"}, {}); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("experiment 'fig8a' has no algorithm 'ddqn' (it has: bqhd)")));
  EXPECT_THAT([&] { keep_only(spec, {}, {"Chain-10"}); },
              ::testing::ThrowsMessage<Error>(HasSubstr("has no environment 'Chain-10'")));
  EXPECT_THAT([&] { keep_only(spec, {}, {}, {"zoo"}); },
              ::testing::ThrowsMessage<Error>(HasSubstr("has no variant 'zoo'")));
}

class BadExperimentFile : public testing::ScratchDirectoryTest {
 protected:
  std::string error_of(const std::string& text) {
    write_file("bad.toml", text);
    return testing::error_of([&] { load_experiment(dir_, "bad", false); });
  }
};

constexpr const char* kValid =
    "algos = [\"bqhd\"]\nenvs = [\"CartPole-v1\"]\nepisodes = 5\nplots = [\"final_return\"]\n";

TEST_F(BadExperimentFile, ValidFileLoads) { EXPECT_EQ(error_of(kValid), "no error"); }

TEST_F(BadExperimentFile, NamesAnUnknownKeyWithItsLine) {
  EXPECT_THAT(error_of(std::string(kValid) + "epsiodes = 3\n"),
              ::testing::AllOf(HasSubstr("bad.toml:5"), HasSubstr("unknown key 'epsiodes'")));
}

TEST_F(BadExperimentFile, RejectsMalformedToml) {
  EXPECT_THAT(error_of("algos = [\"bqhd\"\n"), HasSubstr("malformed TOML"));
}

TEST_F(BadExperimentFile, RejectsAnUnknownEnvironment) {
  EXPECT_THAT(error_of("algos = [\"bqhd\"]\nenvs = [\"CartPole-v9\"]\nepisodes = 5\n"),
              HasSubstr("CartPole-v9"));
}

TEST_F(BadExperimentFile, RejectsBothEpisodesAndStepsOrNeither) {
  EXPECT_THAT(error_of("algos = [\"bqhd\"]\nenvs = [\"CartPole-v1\"]\n"),
              HasSubstr("exactly one of 'episodes' and 'steps'"));
}

TEST_F(BadExperimentFile, RejectsANonPositiveSize) {
  EXPECT_THAT(error_of("algos = [\"bqhd\"]\nenvs = [\"CartPole-v1\"]\nepisodes = 0\n"),
              HasSubstr("'episodes' must be a positive whole number"));
}

TEST_F(BadExperimentFile, RejectsAVariantWhoseOverrideIsOutOfRange) {
  EXPECT_THAT(
      error_of(std::string(kValid) + "[[variants]]\nname = \"p=2\"\nset = [\"mask_prob=2\"]\n"),
      ::testing::AllOf(HasSubstr("variant 'p=2'"), HasSubstr("mask_prob")));
}

TEST_F(BadExperimentFile, RejectsAnExperimentWideOverrideOfAnUnknownKey) {
  EXPECT_THAT(error_of(std::string("set = [\"no_such_key=1\"]\n") + kValid),
              HasSubstr("no_such_key"));
}

TEST_F(BadExperimentFile, RejectsAVariantNameThatIsNotAPlainDirectoryName) {
  EXPECT_THAT(error_of(std::string(kValid) + "[[variants]]\nname = \"../up\"\n"),
              HasSubstr("variant name '../up'"));
}

TEST_F(BadExperimentFile, RejectsAVariantForAnAlgorithmTheExperimentDoesNotRun) {
  EXPECT_THAT(error_of(std::string(kValid) + "[[variants]]\nname = \"x\"\nalgos = [\"qhd\"]\n"),
              HasSubstr("names algorithm 'qhd'"));
}

TEST_F(BadExperimentFile, RejectsAnUnknownPlot) {
  EXPECT_THAT(error_of("algos = [\"bqhd\"]\nenvs = [\"CartPole-v1\"]\nepisodes = 5\n"
                       "plots = [\"pie\"]\n"),
              HasSubstr("unknown plot 'pie'"));
}

TEST_F(BadExperimentFile, RejectsABaselineThatIsNotAVariant) {
  EXPECT_THAT(error_of(std::string(kValid) + "baseline = \"none\"\n"),
              HasSubstr("baseline 'none'"));
}

TEST_F(BadExperimentFile, ListsTheKnownExperimentsForAnUnknownName) {
  write_file("known.toml", kValid);
  try {
    load_experiment(dir_, "unknown", false);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(),
                ::testing::AllOf(HasSubstr("no experiment 'unknown'"), HasSubstr("known")));
  }
}

}  // namespace
}  // namespace hdrl

// The DQN baselines' presets and keys, which need no LibTorch: this test runs in every build.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/task_defaults.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

TEST(DdqnConfig, PresetHasTheDefaultsOfTheMethodsKeyTable) {
  const Config ddqn = preset_for("ddqn");
  EXPECT_EQ(ddqn.ensemble_size, 1);
  EXPECT_EQ(ddqn.learning_rate, 1e-3);
  EXPECT_EQ(ddqn.batch_size, 64);
  EXPECT_EQ(ddqn.replay_capacity, 100000);
  EXPECT_EQ(ddqn.epsilon_start, 1.0);
  EXPECT_EQ(ddqn.epsilon_min, 0.05);
  EXPECT_EQ(ddqn.epsilon_decay, 10000);
  EXPECT_EQ(ddqn.target_sync, 100);
  EXPECT_EQ(ddqn.target_sync_unit, CountUnit::steps);
  EXPECT_EQ(ddqn.hidden_sizes, (std::vector<int>{128, 256}));
  EXPECT_EQ(ddqn.threads, 1);
  EXPECT_EQ(ddqn.prior_scale, 0.0);
  EXPECT_NO_THROW(validate(ddqn));
}

TEST(BdqnTdqnConfig, PresetsAreTheGreedyUnmaskedEnsembleWithoutPrior) {
  for (const char* algorithm : {"bdqn", "tdqn"}) {
    const Config config = preset_for(algorithm);
    EXPECT_EQ(config.ensemble_size, 10) << algorithm;
    EXPECT_EQ(config.mask_prob, 1.0) << algorithm;
    EXPECT_EQ(config.epsilon_start, 0.0) << algorithm;
    EXPECT_EQ(config.epsilon_min, 0.0) << algorithm;
    EXPECT_EQ(config.prior_scale, 0.0) << algorithm;
    EXPECT_EQ(config.learning_rate, 1e-3) << algorithm;
    EXPECT_EQ(config.batch_size, 64) << algorithm;
    EXPECT_NO_THROW(validate(config)) << algorithm;
  }
  EXPECT_EQ(preset_for("bdqn").resample, Resample::episode);
  EXPECT_EQ(preset_for("tdqn").resample, Resample::step);
}

TEST(DdqnConfig, TaskDefaultsLeaveTheObservationsAsTheyAre) {
  for (const char* algorithm : {"ddqn", "tdqn", "bdqn"}) {
    for (const char* env : {"CartPole-v1", "Acrobot-sparse"}) {
      Config config = preset_for(algorithm);
      apply_task_defaults(config, env, algorithm);
      EXPECT_EQ(config, preset_for(algorithm)) << algorithm << " on " << env;
    }
  }
}

// configs/zoo/: one file of rl-zoo's DQN settings per task the issue names, each a valid config of
// every DQN algorithm, epsilon-greedy for DDQN alone.
TEST(ZooConfigs, AreValidForEveryDqnAlgorithmAndLeaveTheEnsemblesGreedy) {
  const std::filesystem::path zoo = std::filesystem::path(HDRL_SOURCE_DIR) / "configs" / "zoo";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(zoo)) {
    const std::string task = entry.path().stem().string();
    SCOPED_TRACE(task);
    EXPECT_NO_THROW(make_env(task == "Chain" ? "Chain-10" : task)) << "no such environment";
    for (const std::string_view algorithm : dqn_algorithms()) {
      Config config = preset_for(algorithm);
      apply_toml_file(config, entry.path(), {.selected = algorithm, .known = all_algorithms()});
      EXPECT_NO_THROW(validate(config)) << algorithm;
      EXPECT_EQ(config.hidden_sizes, (std::vector<int>{256, 256})) << algorithm;
      EXPECT_EQ(config.max_grad_norm, 10.0) << algorithm;
      EXPECT_EQ(config.ensemble_size, preset_for(algorithm).ensemble_size) << algorithm;
      EXPECT_EQ(config.epsilon_start, algorithm == "ddqn" ? 1.0 : 0.0) << algorithm;
    }
    ++files;
  }
  EXPECT_EQ(files, 8);
}

// configs/bsuite/boot_dqn.toml: bsuite's bootstrapped DQN, a valid BDQN config with prior networks.
TEST(BsuiteConfig, GivesBdqnTwentyNetworksWithPriorsAndHalfMasks) {
  Config config = preset_for("bdqn");
  apply_toml_file(config,
                  std::filesystem::path(HDRL_SOURCE_DIR) / "configs" / "bsuite" / "boot_dqn.toml",
                  {.selected = "bdqn", .known = all_algorithms()});
  EXPECT_NO_THROW(validate(config));
  EXPECT_EQ(config.ensemble_size, 20);
  EXPECT_EQ(config.hidden_sizes, (std::vector<int>{50, 50}));
  EXPECT_EQ(config.prior_scale, 3.0);
  EXPECT_EQ(config.mask_prob, 0.5);
  EXPECT_EQ(config.target_sync, 4);
}

TEST(DdqnConfig, ReadsHiddenSizesFromSetAndToml) {
  Config config = preset_for("ddqn");
  apply_assignment(config, "hidden_sizes=64, 32,16");
  EXPECT_EQ(config.hidden_sizes, (std::vector<int>{64, 32, 16}));
  apply_toml_text(config, "hidden_sizes = [8]\nthreads = 2\n", "c.toml");
  EXPECT_EQ(config.hidden_sizes, (std::vector<int>{8}));
  EXPECT_EQ(config.threads, 2);
  apply_toml_text(config, "hidden_sizes = []\n", "c.toml");
  EXPECT_TRUE(config.hidden_sizes.empty());  // a linear Q-function
  EXPECT_THROW(apply_assignment(config, "hidden_sizes=64,1.5"), Error);
  EXPECT_THROW(apply_toml_text(config, "hidden_sizes = [64, 1.5]\n", "c.toml"), Error);
  config.hidden_sizes = {64, 0};
  try {
    validate(config);
    ADD_FAILURE() << "a layer of width 0 passed";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("'hidden_sizes'"));
  }
}

TEST(DdqnConfig, ListsEveryAlgorithmHdcFirst) {
  EXPECT_EQ(all_algorithms(),
            (std::vector<std::string_view>{"qhd", "tqhd", "bqhd", "ddqn", "tdqn", "bdqn"}));
  try {
    preset_for("dqn9");
    ADD_FAILURE() << "an unknown name passed";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("ddqn, tdqn, bdqn"));
  }
}

}  // namespace
}  // namespace hdrl

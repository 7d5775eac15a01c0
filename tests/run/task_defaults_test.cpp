#include "hdrl/run/task_defaults.hpp"

#include <gtest/gtest.h>

namespace hdrl {
namespace {

TEST(TaskDefaults, GiveCartPoleItsMeasuredBandwidth) {
  for (const char* env : {"CartPole-v1", "CartPole-long"}) {
    Config config = preset_for("bqhd");
    apply_task_defaults(config, env, "bqhd");
    EXPECT_EQ(config.obs_scale, (std::vector<double>{2, 2, 20, 3})) << env;
    EXPECT_EQ(config.prior_scale, 150.0) << env;
  }
}

TEST(TaskDefaults, GiveBqhdALongerHorizonOnlyWhereEpisodesLast2000Steps) {
  Config long_episodes = preset_for("bqhd");
  apply_task_defaults(long_episodes, "CartPole-long", "bqhd");
  EXPECT_EQ(long_episodes.gamma, 0.997);
  Config short_episodes = preset_for("bqhd");
  apply_task_defaults(short_episodes, "CartPole-v1", "bqhd");
  EXPECT_EQ(short_episodes.gamma, preset_for("bqhd").gamma);
  for (const char* algorithm : {"qhd", "tqhd"}) {
    Config config = preset_for(algorithm);
    apply_task_defaults(config, "CartPole-long", algorithm);
    EXPECT_EQ(config.gamma, preset_for(algorithm).gamma) << algorithm;
  }
}

TEST(TaskDefaults, GiveThePriorOnlyToTheEnsembles) {
  Config qhd = preset_for("qhd");
  apply_task_defaults(qhd, "CartPole-v1", "qhd");
  EXPECT_EQ(qhd.prior_scale, 0.0);
  EXPECT_EQ(qhd.obs_scale, (std::vector<double>{2, 2, 20, 3}));
}

TEST(TaskDefaults, KeepAcrobotSparsesPriorSmall) {
  Config config = preset_for("bqhd");
  apply_task_defaults(config, "Acrobot-sparse", "bqhd");
  EXPECT_EQ(config.prior_unit, PriorUnit::element);
  EXPECT_EQ(config.prior_scale, 5.0);
}

TEST(TaskDefaults, GiveAcrobotSparsesBqhdHalfTheBandwidthAndTargetsOverThreeSteps) {
  Config bqhd = preset_for("bqhd");
  apply_task_defaults(bqhd, "Acrobot-sparse", "bqhd");
  EXPECT_EQ(bqhd.obs_scale, (std::vector<double>{0.5, 0.5, 0.5, 0.5, 0.15, 0.075}));
  EXPECT_EQ(bqhd.learning_rate, 0.035);
  EXPECT_EQ(bqhd.n_step, 3);
  for (const char* algorithm : {"qhd", "tqhd"}) {
    Config config = preset_for(algorithm);
    apply_task_defaults(config, "Acrobot-sparse", algorithm);
    EXPECT_EQ(config.obs_scale, (std::vector<double>{1, 1, 1, 1, 0.3, 0.15})) << algorithm;
    EXPECT_EQ(config.learning_rate, preset_for(algorithm).learning_rate) << algorithm;
    EXPECT_EQ(config.n_step, 1) << algorithm;
  }
}

TEST(TaskDefaults, GiveLunarLanderTouchdownsBqhdTargetsOverTwentyStepsAtASmallerStep) {
  Config bqhd = preset_for("bqhd");
  apply_task_defaults(bqhd, "LunarLander-touchdown", "bqhd");
  EXPECT_EQ(bqhd.n_step, 20);
  EXPECT_EQ(bqhd.obs_scale, (std::vector<double>{1.5}));
  EXPECT_EQ(bqhd.learning_rate, 0.035);
  Config bdqn = preset_for("bdqn");
  apply_task_defaults(bdqn, "LunarLander-touchdown", "bdqn");
  EXPECT_EQ(bdqn.n_step, 1);
  EXPECT_EQ(bdqn.learning_rate, preset_for("bdqn").learning_rate);
}

TEST(TaskDefaults, HoldForEveryLengthOfTheChain) {
  for (const char* env : {"Chain-10", "Chain-37", "Chain-100"}) {
    Config config = preset_for("bqhd");
    apply_task_defaults(config, env, "bqhd");
    EXPECT_EQ(config.obs_scale, (std::vector<double>{0.07})) << env;
    EXPECT_EQ(config.learning_starts, 20) << env;
    EXPECT_EQ(config.learning_starts_unit, CountUnit::episodes) << env;
    EXPECT_EQ(config.gamma, 0.999) << env;
    EXPECT_EQ(config.n_step, 20) << env;
    EXPECT_EQ(config.prior_scale, 0.5) << env;
  }
  for (const char* algorithm : {"qhd", "tqhd"}) {
    Config config = preset_for(algorithm);
    apply_task_defaults(config, "Chain-20", algorithm);
    EXPECT_EQ(config.obs_scale, (std::vector<double>{0.05})) << algorithm;
    EXPECT_EQ(config.learning_starts, 700) << algorithm;
    EXPECT_EQ(config.learning_starts_unit, CountUnit::steps) << algorithm;
    EXPECT_EQ(config.gamma, 0.99) << algorithm;
  }
  Config qhd = preset_for("qhd");
  apply_task_defaults(qhd, "Chain-20", "qhd");
  EXPECT_EQ(qhd.prior_scale, 0.0);
}

TEST(TaskDefaults, HoldForEverySizeOfTheDeepSea) {
  for (const char* env : {"DeepSea-10", "DeepSea-50"}) {
    Config config = preset_for("bqhd");
    apply_task_defaults(config, env, "bqhd");
    EXPECT_EQ(config.obs_scale, (std::vector<double>{3})) << env;
    EXPECT_EQ(config.learning_rate, 0.5) << env;
    EXPECT_EQ(config.prior_scale, 2.0) << env;
    EXPECT_EQ(config.ensemble_size, 20) << env;
  }
  Config qhd = preset_for("qhd");
  apply_task_defaults(qhd, "DeepSea-20", "qhd");
  EXPECT_EQ(qhd.learning_rate, 0.5);
  EXPECT_EQ(qhd.prior_scale, 0.0);
  EXPECT_EQ(qhd.ensemble_size, 1);
  Config bdqn = preset_for("bdqn");
  apply_task_defaults(bdqn, "DeepSea-20", "bdqn");
  EXPECT_EQ(bdqn, preset_for("bdqn"));
}

TEST(TaskDefaults, LeaveATaskWithoutDefaultsAlone) {
  for (const char* env : {"MountainCar-v0", "DeepSea-", "Chain-", "Chain-1x"}) {
    Config config = preset_for("bqhd");
    apply_task_defaults(config, env, "bqhd");
    EXPECT_EQ(config, preset_for("bqhd")) << env;
    EXPECT_TRUE(task_defaults(env).empty()) << env;
  }
}

TEST(TaskDefaults, ExplainEveryEntry) {
  for (const char* env :
       {"CartPole-v1", "CartPole-long", "Acrobot-v1", "Acrobot-sparse", "Chain-10", "DeepSea-10"}) {
    for (const auto& entry : task_defaults(env)) EXPECT_FALSE(entry.why.empty()) << env;
  }
}

}  // namespace
}  // namespace hdrl

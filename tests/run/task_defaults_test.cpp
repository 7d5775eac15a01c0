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

TEST(TaskDefaults, GiveThePriorOnlyToTheEnsembles) {
  Config qhd = preset_for("qhd");
  apply_task_defaults(qhd, "CartPole-v1", "qhd");
  EXPECT_EQ(qhd.prior_scale, 0.0);
  EXPECT_EQ(qhd.obs_scale, (std::vector<double>{2, 2, 20, 3}));
}

TEST(TaskDefaults, LeaveATaskWithoutDefaultsAlone) {
  Config config = preset_for("bqhd");
  apply_task_defaults(config, "Chain-10", "bqhd");
  EXPECT_EQ(config, preset_for("bqhd"));
  EXPECT_TRUE(task_defaults("Chain-10").empty());
}

TEST(TaskDefaults, ExplainEveryEntry) {
  for (const char* env : {"CartPole-v1", "CartPole-long", "Acrobot-v1", "Acrobot-sparse"}) {
    for (const auto& entry : task_defaults(env)) EXPECT_FALSE(entry.why.empty()) << env;
  }
}

}  // namespace
}  // namespace hdrl

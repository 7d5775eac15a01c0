#include "hdrl/agents/algorithms.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "../support/error_of.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

using testing::error_of;

TEST(Algorithms, QhdPresetIsOneZeroModelWithoutPriorActingEpsilonGreedy) {
  const Config qhd = preset_for("qhd");
  EXPECT_EQ(qhd.dim, 6000);
  EXPECT_EQ(qhd.ensemble_size, 1);
  EXPECT_EQ(qhd.prior_scale, 0.0);
  EXPECT_EQ(qhd.model_init, ModelInit::zero);
  EXPECT_EQ(qhd.epsilon_start, 1.0);
  EXPECT_EQ(qhd.epsilon_min, 0.05);
  EXPECT_EQ(qhd.epsilon_decay, 10000);
}

TEST(Algorithms, EnsemblePresetsDifferOnlyInWhenTheyResample) {
  Config tqhd = preset_for("tqhd");
  const Config bqhd = preset_for("bqhd");
  EXPECT_EQ(tqhd.resample, Resample::step);
  EXPECT_EQ(bqhd.resample, Resample::episode);
  EXPECT_EQ(bqhd.dim, 2000);
  EXPECT_EQ(bqhd.ensemble_size, 10);
  EXPECT_EQ(bqhd.prior_scale, 5.0);
  EXPECT_EQ(bqhd.mask_prob, 1.0);
  EXPECT_EQ(bqhd.epsilon_start, 0.0);
  tqhd.resample = Resample::episode;
  EXPECT_EQ(tqhd, bqhd);
}

TEST(Algorithms, RejectsAnUnknownAlgorithmNamingTheKnownOnes) {
  EXPECT_THAT(error_of([] { preset_for("dqn9"); }), HasSubstr("unknown algorithm 'dqn9'"));
}

TEST(Algorithms, TableOneSwitchesDefaultToTheOptimisedAgent) {
  for (const auto algorithm : hdc_algorithms()) {
    const Config config = preset_for(algorithm);
    EXPECT_FALSE(config.pre_encode) << algorithm;
    EXPECT_TRUE(config.batch_encode) << algorithm;
    EXPECT_EQ(config.mask_draw, MaskDraw::per_transition) << algorithm;
    EXPECT_TRUE(config.stacked) << algorithm;
  }
}

TEST(Algorithms, EveryHdcPresetIsAValidConfig) {
  for (const auto algorithm : hdc_algorithms()) EXPECT_NO_THROW(validate(preset_for(algorithm)));
}

TEST(Algorithms, AreListedOnceEachHdcFirst) {
  const auto& names = all_algorithms();
  EXPECT_EQ(std::set<std::string_view>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names.front(), "qhd");
  EXPECT_EQ(hdc_algorithms().size() + dqn_algorithms().size(), names.size());
}

TEST(Algorithms, MakeAgentBuildsAnHdcAgentForEveryHdcAlgorithm) {
  for (const auto algorithm : hdc_algorithms()) {
    const auto agent = make_agent(algorithm, preset_for(algorithm), 4, 2, 0);
    EXPECT_NE(dynamic_cast<const HdcAgent*>(agent.get()), nullptr) << algorithm;
  }
}

TEST(Algorithms, MakeAgentRejectsAnUnknownAlgorithm) {
  EXPECT_THAT(error_of([] { make_agent("dqn9", Config{}, 4, 2, 0); }),
              HasSubstr("unknown algorithm 'dqn9'"));
}

}  // namespace
}  // namespace hdrl

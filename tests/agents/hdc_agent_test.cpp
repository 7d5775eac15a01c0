#include "hdrl/agents/hdc_agent.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "../support/acting_members.hpp"
#include "../support/greedy_evaluation.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

Config small(std::string_view algorithm) {
  Config config = preset_for(algorithm);
  config.dim = 256;
  config.batch_size = 4;
  return config;
}

const std::vector<float> kObservation{0.01F, -0.02F, 0.03F, 0.04F};

void feed(HdcAgent& agent, int transitions, bool terminated = false) {
  for (int t = 0; t < transitions; ++t) {
    const std::vector<float> next{0.01F * static_cast<float>(t), 0.0F, -0.01F, 0.02F};
    agent.observe({kObservation, t % 2, 1.0, next, terminated, false});
  }
}

TEST(HdcAgent, TqhdMayChangeItsActingSubModelBetweenSteps) {
  HdcAgent agent(small("tqhd"), 4, 2, 0);
  const auto members = testing::members_acting_within_an_episode(agent, kObservation, /*steps=*/50);
  EXPECT_GT(members.size(), 3U);
}

TEST(HdcAgent, BqhdKeepsItsActingSubModelForAWholeEpisode) {
  HdcAgent agent(small("bqhd"), 4, 2, 0);
  const auto acting = testing::members_acting_across_episodes(agent, kObservation, /*episodes=*/30,
                                                              /*steps_per_episode=*/20);
  EXPECT_EQ(acting.changes_within_episodes, 0);
  EXPECT_GT(acting.members.size(), 3U);
}

TEST(HdcAgent, QhdDecaysEpsilonLinearlyOverItsSchedule) {
  Config config = small("qhd");
  config.epsilon_decay = 100;
  HdcAgent agent(config, 4, 2, 0);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 1.0);
  feed(agent, 50);
  EXPECT_NEAR(agent.epsilon(), 0.525, 1e-12);
  feed(agent, 100);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.05);
}

TEST(HdcAgent, BreaksTiesBetweenEqualQValuesAtRandom) {
  // A zero model values every action alike; always taking the first would never explore.
  Config config = small("qhd");
  config.epsilon_start = 0.0;
  config.epsilon_min = 0.0;
  HdcAgent agent(config, 4, 3, 0);
  agent.on_episode_start();
  std::set<int> actions;
  for (int t = 0; t < 60; ++t) actions.insert(agent.act(kObservation));
  EXPECT_EQ(actions, (std::set<int>{0, 1, 2}));
}

TEST(HdcAgent, DrawsABernoulliMaskForEveryStoredTransition) {
  Config config = small("bqhd");
  config.mask_prob = 0.5;
  HdcAgent agent(config, 4, 2, 0);
  feed(agent, 400);
  int ones = 0;
  std::set<std::uint64_t> distinct;  // each mask as the bits of one integer (k <= 64)
  for (int i = 0; i < agent.replay().size(); ++i) {
    std::uint64_t bits = 0;
    for (const auto bit : agent.replay().mask(i)) {
      ones += bit;
      bits = (bits << 1U) | bit;
    }
    distinct.insert(bits);
  }
  EXPECT_NEAR(ones / (400.0 * config.ensemble_size), 0.5, 0.05);
  EXPECT_GT(distinct.size(), 100U);
}

TEST(HdcAgent, StoresAllOnesMasksWhenMaskProbIsOne) {
  HdcAgent agent(small("bqhd"), 4, 2, 0);
  feed(agent, 20);
  for (int i = 0; i < agent.replay().size(); ++i) {
    for (const auto bit : agent.replay().mask(i)) EXPECT_EQ(bit, 1);
  }
}

TEST(HdcAgent, EvaluatingGreedilyBetweenStepsLeavesTrainingAsItWas) {
  for (const char* algorithm : {"qhd", "bqhd"}) {
    for (const bool pre_encode : {false, true}) {
      Config config = small(algorithm);
      config.pre_encode = pre_encode;
      HdcAgent evaluated(config, 4, 3, 5);
      HdcAgent plain(config, 4, 3, 5);
      const auto with = testing::train_on_script(evaluated, 120, /*evaluate_between=*/true);
      const auto without = testing::train_on_script(plain, 120, /*evaluate_between=*/false);
      ASSERT_GT(without.updates, 100) << algorithm;
      EXPECT_EQ(with, without) << algorithm << (pre_encode ? " pre-encoded" : "");
      EXPECT_EQ(evaluated.ensemble().weights(), plain.ensemble().weights()) << algorithm;
    }
  }
}

TEST(HdcAgent, ActsGreedilyByTheMajorityOfItsSubModels) {
  Config config = small("bqhd");
  config.prior_scale = 3.0;  // members that disagree
  HdcAgent agent(config, 4, 3, 2);
  const auto check = testing::check_majority_vote(agent, config.ensemble_size, 3);
  EXPECT_EQ(check.mismatches, 0);
  EXPECT_GT(check.actions_chosen, 1U) << "the vote should depend on the observation";
}

TEST(HdcAgent, TrainsOnceTheBufferHoldsAMinibatch) {
  HdcAgent agent(small("bqhd"), 4, 2, 0);
  const RowMatrix initial = agent.ensemble().weights();
  feed(agent, 3);
  EXPECT_EQ(agent.updates(), 0);
  EXPECT_EQ(agent.ensemble().weights(), initial);
  feed(agent, 5);
  EXPECT_EQ(agent.updates(), 5);
  EXPECT_NE(agent.ensemble().weights(), initial);
}

TEST(HdcAgent, StopsMovingItsModelOnceItsStepHasDecayedToZero) {
  Config config = small("bqhd");
  config.learning_rate_decay = 10;
  config.learning_rate_final_ratio = 0;
  HdcAgent agent(config, 4, 2, 0);
  const RowMatrix initial = agent.ensemble().weights();
  feed(agent, 5);
  EXPECT_DOUBLE_EQ(agent.learning_rate(), 0.025);
  EXPECT_NE(agent.ensemble().weights(), initial);
  feed(agent, 5);
  const RowMatrix decayed = agent.ensemble().weights();
  feed(agent, 5);
  EXPECT_EQ(agent.updates(), 12);
  EXPECT_EQ(agent.ensemble().weights(), decayed);
}

TEST(HdcAgent, SyncsItsTargetEveryTargetSyncSteps) {
  Config config = small("bqhd");
  config.target_sync = 10;
  HdcAgent agent(config, 4, 2, 0);
  feed(agent, 9);
  EXPECT_NE(agent.ensemble().target_weights(), agent.ensemble().weights());
  feed(agent, 1);
  EXPECT_EQ(agent.ensemble().target_weights(), agent.ensemble().weights());
}

TEST(HdcAgent, RejectsANanObservation) {
  HdcAgent agent(small("bqhd"), 4, 2, 0);
  agent.on_episode_start();
  const std::vector<float> bad{0.0F, std::numeric_limits<float>::quiet_NaN(), 0.0F, 0.0F};
  EXPECT_THAT([&] { agent.act(bad); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("component 1 is nan")));
  EXPECT_THROW(agent.observe({kObservation, 0, 1.0, bad, false, false}), Error);
}

TEST(HdcAgent, RejectsAnObservationOfTheWrongSize) {
  HdcAgent agent(small("bqhd"), 4, 2, 0);
  agent.on_episode_start();
  const std::vector<float> short_observation{0.0F, 0.0F};
  EXPECT_THROW(agent.act(short_observation), Error);
}

TEST(HdcAgent, RejectsAnObsScaleThatDoesNotFitTheObservation) {
  Config config = small("bqhd");
  config.obs_scale = {1.0, 2.0};
  EXPECT_THAT([&] { HdcAgent(config, 4, 2, 0); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("obs_scale has 2 values")));
}

TEST(HdcAgent, ActsTheSameForTheSameSeed) {
  HdcAgent first(small("tqhd"), 4, 2, 9);
  HdcAgent second(small("tqhd"), 4, 2, 9);
  first.on_episode_start();
  second.on_episode_start();
  for (int t = 0; t < 40; ++t) {
    ASSERT_EQ(first.act(kObservation), second.act(kObservation));
    feed(first, 1);
    feed(second, 1);
  }
  EXPECT_EQ(first.ensemble().weights(), second.ensemble().weights());
}

}  // namespace
}  // namespace hdrl

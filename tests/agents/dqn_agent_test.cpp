// DqnAgent through its public interface: acting-network choice, epsilon, masks and the prior.

#include "hdrl/agents/dqn/dqn_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "../support/acting_members.hpp"
#include "../support/greedy_evaluation.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

// Small networks: these tests are about the algorithm's bookkeeping, not its capacity.
Config small(std::string_view algorithm) {
  Config config = preset_for(algorithm);
  config.hidden_sizes = {16, 16};
  config.batch_size = 4;
  return config;
}

const std::vector<float> kObservation{0.01F, -0.02F, 0.03F, 0.04F};

void feed(DqnAgent& agent, int transitions) {
  for (int t = 0; t < transitions; ++t) {
    const std::vector<float> next{0.01F * static_cast<float>(t), 0.0F, -0.01F, 0.02F};
    agent.observe({kObservation, t % 2, 1.0, next, t % 7 == 6, false});
  }
}

TEST(TdqnAgent, MayChangeItsActingNetworkBetweenSteps) {
  DqnAgent agent(small("tdqn"), 4, 2, 0);
  const auto members = testing::members_acting_within_an_episode(agent, kObservation, /*steps=*/50);
  EXPECT_GT(members.size(), 3U);
}

TEST(BdqnAgent, KeepsItsActingNetworkForAWholeEpisode) {
  DqnAgent agent(small("bdqn"), 4, 2, 0);
  const auto acting = testing::members_acting_across_episodes(agent, kObservation, /*episodes=*/30,
                                                              /*steps_per_episode=*/20);
  EXPECT_EQ(acting.changes_within_episodes, 0);
  EXPECT_GT(acting.members.size(), 3U);
}

TEST(BdqnAgent, ActsGreedily) {
  // Without epsilon one network gives one action for one observation.
  DqnAgent agent(small("bdqn"), 4, 3, 0);
  agent.on_episode_start();
  std::set<int> actions;
  for (int t = 0; t < 50; ++t) actions.insert(agent.act(kObservation));
  EXPECT_EQ(actions.size(), 1U);
}

TEST(DdqnAgent, DecaysEpsilonLinearlyOverItsSchedule) {
  Config config = small("ddqn");
  config.epsilon_decay = 100;
  DqnAgent agent(config, 4, 2, 0);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 1.0);
  feed(agent, 50);
  EXPECT_NEAR(agent.epsilon(), 0.525, 1e-12);
  feed(agent, 100);
  EXPECT_DOUBLE_EQ(agent.epsilon(), 0.05);
}

TEST(DqnAgent, EvaluatingGreedilyBetweenStepsLeavesTrainingAsItWas) {
  for (const char* algorithm : {"ddqn", "bdqn"}) {
    DqnAgent evaluated(small(algorithm), 4, 3, 5);
    DqnAgent plain(small(algorithm), 4, 3, 5);
    const auto with = testing::train_on_script(evaluated, 120, /*evaluate_between=*/true);
    const auto without = testing::train_on_script(plain, 120, /*evaluate_between=*/false);
    ASSERT_GT(without.updates, 100) << algorithm;
    EXPECT_EQ(with, without) << algorithm;
    EXPECT_EQ(evaluated.member_parameters(0), plain.member_parameters(0)) << algorithm;
  }
}

TEST(BdqnAgent, ActsGreedilyByTheMajorityOfItsNetworks) {
  DqnAgent agent(small("bdqn"), 4, 3, 2);
  const auto check = testing::check_majority_vote(agent, small("bdqn").ensemble_size, 3);
  EXPECT_EQ(check.mismatches, 0);
  EXPECT_GT(check.actions_chosen, 1U) << "the vote should depend on the observation";
}

TEST(DdqnAgent, TrainsOnceTheBufferHoldsAMinibatch) {
  DqnAgent agent(small("ddqn"), 4, 2, 0);
  const std::vector<float> initial = agent.member_parameters(0);
  feed(agent, 3);
  EXPECT_EQ(agent.updates(), 0);
  EXPECT_EQ(agent.member_parameters(0), initial);
  feed(agent, 5);
  EXPECT_EQ(agent.updates(), 5);
  EXPECT_NE(agent.member_parameters(0), initial);
}

TEST(DdqnAgent, StopsMovingItsNetworkOnceAdamsStepHasDecayedToZero) {
  Config config = small("ddqn");
  config.learning_rate_decay = 10;
  config.learning_rate_final_ratio = 0;
  DqnAgent agent(config, 4, 2, 0);
  const std::vector<float> initial = agent.member_parameters(0);
  feed(agent, 5);
  EXPECT_DOUBLE_EQ(agent.learning_rate(), 5e-4);
  EXPECT_NE(agent.member_parameters(0), initial);
  feed(agent, 5);
  const std::vector<float> decayed = agent.member_parameters(0);
  feed(agent, 5);
  EXPECT_EQ(agent.updates(), 12);
  EXPECT_EQ(agent.member_parameters(0), decayed);
}

TEST(DdqnAgent, MakesGradientStepsUpdatesEachTimeOneIsDue) {
  // rl-zoo's CartPole-v1 trains 128 times every 256 steps; here 3 times every 2 steps.
  Config config = small("ddqn");
  config.train_every = 2;
  config.gradient_steps = 3;
  DqnAgent agent(config, 4, 2, 0);
  feed(agent, 8);  // due at steps 4, 6 and 8, the first with a full minibatch of 4
  EXPECT_EQ(agent.updates(), 9);
}

TEST(DdqnAgent, TakesShorterStepsWithItsGradientClippedToATinyNorm) {
  // Adam divides the gradient by its own running size, so clipping shows only once the clipped
  // gradient is far below Adam's epsilon (1e-8): then the step shrinks with it.
  Config clipped = small("ddqn");
  clipped.max_grad_norm = 1e-12;
  DqnAgent plain_agent(small("ddqn"), 4, 2, 0);
  DqnAgent clipped_agent(clipped, 4, 2, 0);
  const std::vector<float> initial = plain_agent.member_parameters(0);
  ASSERT_EQ(clipped_agent.member_parameters(0), initial);
  feed(plain_agent, 4);
  feed(clipped_agent, 4);
  ASSERT_EQ(plain_agent.updates(), 1);
  double plain_step = 0;
  double clipped_step = 0;
  const auto plain_after = plain_agent.member_parameters(0);
  const auto clipped_after = clipped_agent.member_parameters(0);
  for (std::size_t i = 0; i < initial.size(); ++i) {
    plain_step += std::abs(plain_after[i] - initial[i]);
    clipped_step += std::abs(clipped_after[i] - initial[i]);
  }
  EXPECT_GT(plain_step, 0.0);
  EXPECT_LT(clipped_step, 0.01 * plain_step);
}

TEST(BdqnAgent, MaskedOutNetworksKeepTheirParametersOnThatTransition) {
  // One stored transition, sampled as a minibatch of one: each network's first update sees it
  // exactly when its mask bit is set. (Only the first update shows this: later, Adam's momentum
  // keeps moving a network whose gradient is zero.)
  Config config = small("bdqn");
  config.mask_prob = 0.5;
  config.batch_size = 1;
  config.replay_capacity = 1;
  DqnAgent agent(config, 4, 2, 0);
  std::vector<std::vector<float>> before;
  for (int i = 0; i < config.ensemble_size; ++i) before.push_back(agent.member_parameters(i));
  feed(agent, 1);
  ASSERT_EQ(agent.updates(), 1);
  const auto mask = agent.replay().mask(0);
  std::set<int> bits(mask.begin(), mask.end());
  ASSERT_EQ(bits, (std::set<int>{0, 1})) << "this seed should give a mixed mask";
  for (int i = 0; i < config.ensemble_size; ++i) {
    if (mask[static_cast<std::size_t>(i)] == 0) {
      EXPECT_EQ(agent.member_parameters(i), before[static_cast<std::size_t>(i)]) << "network " << i;
    } else {
      EXPECT_NE(agent.member_parameters(i), before[static_cast<std::size_t>(i)]) << "network " << i;
    }
  }
}

TEST(BdqnAgent, AddsItsPriorNetworkToEveryQValue) {
  // The same seed gives the same trainable networks with or without a prior, so any change in
  // the greedy actions comes from the prior.
  Config plain = small("bdqn");
  Config with_prior = plain;
  with_prior.prior_scale = 10.0;
  DqnAgent without(plain, 4, 3, 1);
  DqnAgent with(with_prior, 4, 3, 1);
  EXPECT_EQ(without.member_parameters(0), with.member_parameters(0));
  without.on_episode_start();
  with.on_episode_start();
  int differing = 0;
  for (int t = 0; t < 50; ++t) {
    const float x = 0.2F * static_cast<float>(t - 25);
    const std::vector<float> observation{x, -x, 0.5F * x, 1.0F};
    differing += without.act(observation) != with.act(observation) ? 1 : 0;
  }
  EXPECT_GT(differing, 0);
  feed(with, 10);
  EXPECT_EQ(with.updates(), 7);
}

TEST(DdqnAgent, RejectsAnObservationOfTheWrongSizeOrNotFinite) {
  DqnAgent agent(small("ddqn"), 4, 2, 0);
  EXPECT_THROW(agent.act(std::vector<float>{1.0F, 2.0F}), Error);
  EXPECT_THROW(agent.act(std::vector<float>{1.0F, 2.0F, NAN, 0.0F}), Error);
}

}  // namespace
}  // namespace hdrl

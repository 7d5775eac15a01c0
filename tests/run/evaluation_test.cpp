// Greedy evaluation on scripted episodes: greedy actions alone, whole episodes, a seed for the
// first reset only.

#include "hdrl/run/evaluation.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "../support/scripted_run.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using testing::ScriptedAgent;
using testing::ScriptedEnv;

TEST(EvaluateGreedily, PlaysWholeEpisodesWithGreedyActionsAlone) {
  ScriptedEnv env(4);
  ScriptedAgent agent;
  // The greedy action 0 earns 1 a step: four steps return 4, terminated or truncated.
  EXPECT_EQ(evaluate_greedily(env, agent, 3, 11), (std::vector<double>{4, 4, 4}));
  EXPECT_EQ(agent.greedy_acts, 12);
  EXPECT_EQ(agent.starts, 0);
  EXPECT_TRUE(agent.transitions.empty()) << "evaluation must not train";
  EXPECT_EQ(env.seeds, (std::vector<std::optional<std::uint64_t>>{11, std::nullopt, std::nullopt}));
}

TEST(EvaluateGreedily, ContinuesTheGeneratorWithoutASeed) {
  ScriptedEnv env(2);
  ScriptedAgent agent;
  evaluate_greedily(env, agent, 2, std::nullopt);
  EXPECT_EQ(env.seeds, (std::vector<std::optional<std::uint64_t>>{std::nullopt, std::nullopt}));
}

TEST(EvaluateGreedily, NeedsEpisodesAndSeedsApartFromTraining) {
  ScriptedEnv env(2);
  ScriptedAgent agent;
  EXPECT_THROW(evaluate_greedily(env, agent, 0, 1), Error);
  EXPECT_NE(evaluation_seed(0), 0U);
  EXPECT_NE(evaluation_seed(0), evaluation_seed(1));
  EXPECT_EQ(evaluation_seed(3), evaluation_seed(3));
}

}  // namespace
}  // namespace hdrl

#include "hdrl/run/make_policy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hdrl/agents/lunar_lander_heuristic.hpp"
#include "hdrl/agents/random_policy.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(MakePolicy, GivesTheRandomPolicyForAnyEnvironment) {
  for (const char* env : {"CartPole-v1", "Chain-10", "LunarLander-sparse"}) {
    EXPECT_NE(dynamic_cast<RandomPolicy*>(make_policy("random", env, 2, 0).get()), nullptr) << env;
  }
}

TEST(MakePolicy, GivesTheHeuristicForEveryLunarLanderVariant) {
  for (const char* env : {"LunarLander-v3", "LunarLander-sparse"}) {
    EXPECT_NE(dynamic_cast<LunarLanderHeuristic*>(make_policy("heuristic", env, 4, 0).get()),
              nullptr)
        << env;
  }
}

TEST(MakePolicy, RefusesTheHeuristicForOtherEnvironments) {
  EXPECT_THAT([] { make_policy("heuristic", "CartPole-v1", 2, 0); },
              ThrowsMessage<Error>(
                  AllOf(HasSubstr("CartPole-v1 has no heuristic"), HasSubstr("--policy random"))));
}

TEST(MakePolicy, NamesTheKnownPoliciesForAnUnknownOne) {
  EXPECT_THAT(
      [] { make_policy("greedy", "CartPole-v1", 2, 0); },
      ThrowsMessage<Error>(HasSubstr("unknown policy 'greedy' (policies: heuristic, random)")));
}

}  // namespace
}  // namespace hdrl

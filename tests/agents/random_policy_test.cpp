#include "hdrl/agents/random_policy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const Observation kAnyObservation(8, 0.0F);

TEST(RandomPolicy, DrawsEveryActionAndNoOther) {
  RandomPolicy policy(4, 0);
  std::set<int> seen;
  for (int i = 0; i < 400; ++i) seen.insert(policy.act(kAnyObservation));
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3}));
}

TEST(RandomPolicy, RepeatsItsActionsForTheSameSeedOnly) {
  RandomPolicy first(4, 7), second(4, 7), other(4, 8);
  std::vector<int> a, b, c;
  for (int i = 0; i < 50; ++i) {
    a.push_back(first.act(kAnyObservation));
    b.push_back(second.act(kAnyObservation));
    c.push_back(other.act(kAnyObservation));
  }
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(RandomPolicy, NeedsAtLeastOneAction) {
  EXPECT_THAT([] { RandomPolicy(0, 0); },
              ThrowsMessage<Error>(HasSubstr("at least one action, got 0")));
}

TEST(RandomPolicy, CrashesTheLunarLanderInNearlyEveryEpisode) {
  const auto env = make_env("LunarLander-v3");
  RandomPolicy policy(env->action_space().n, 0);
  const int episodes = 100;
  int crashes = 0;
  Observation observation = env->reset(0);
  for (int episode = 0; episode < episodes; ++episode) {
    StepResult result;
    do {
      result = env->step(policy.act(observation));
      observation = result.observation;
    } while (!result.terminated && !result.truncated);
    crashes += result.terminated && result.reward == -100.0 ? 1 : 0;
    observation = env->reset();
  }
  EXPECT_GE(crashes, 95);
}

}  // namespace
}  // namespace hdrl

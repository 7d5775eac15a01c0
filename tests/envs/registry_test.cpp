#include "hdrl/envs/registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const EnvInfo& info_of(const std::vector<EnvInfo>& infos, const std::string& name) {
  for (const auto& info : infos) {
    if (info.name == name) return info;
  }
  throw std::runtime_error(name + " is not registered");
}

bool is_family(const EnvInfo& info) { return info.observation_size == 0; }

// A listed name that make_env accepts: a family's "Chain-N" becomes "Chain-10".
std::string instance_of(const EnvInfo& info) {
  return is_family(info) ? info.name.substr(0, info.name.size() - 1) + "10" : info.name;
}

TEST(Registry, ListsEveryEnvironmentWithItsSizesAndTimeLimit) {
  const auto infos = registered_envs();
  struct Expected {
    const char* name;
    std::size_t observation_size;
    int action_count;
    int time_limit;
  };
  for (const auto& expected :
       {Expected{"CartPole-v1", 4, 2, 500}, Expected{"CartPole-long", 4, 2, 2000},
        Expected{"Acrobot-v1", 6, 3, 500}, Expected{"Acrobot-sparse", 6, 3, 250},
        Expected{"MountainCar-v0", 2, 3, 200}}) {
    SCOPED_TRACE(expected.name);
    const EnvInfo& info = info_of(infos, expected.name);
    EXPECT_EQ(info.observation_size, expected.observation_size);
    EXPECT_EQ(info.action_count, expected.action_count);
    EXPECT_EQ(info.time_limit, expected.time_limit);
    EXPECT_FALSE(info.description.empty());
  }
  for (const char* family : {"Chain-N", "DeepSea-N"}) {
    SCOPED_TRACE(family);
    const EnvInfo& info = info_of(infos, family);
    EXPECT_EQ(info.observation_size, 0U);
    EXPECT_EQ(info.action_count, 2);
    EXPECT_EQ(info.time_limit, std::nullopt);
  }
  EXPECT_EQ(info_of(infos, "Chain-N").observation_size_in_n, "N");
  EXPECT_EQ(info_of(infos, "DeepSea-N").observation_size_in_n, "N*N");
}

TEST(Registry, EveryListedEnvironmentCanBeMadeWithTheListedSizes) {
  for (const auto& info : registered_envs()) {
    SCOPED_TRACE(info.name);
    const auto env = make_env(instance_of(info));
    if (!is_family(info)) {
      EXPECT_EQ(env->reset(0).size(), info.observation_size);
    }
    EXPECT_EQ(env->action_space().n, info.action_count);
  }
  EXPECT_EQ(make_env("Chain-10")->reset(0).size(), 10U);
  EXPECT_EQ(make_env("DeepSea-10")->reset(0).size(), 100U);
}

// Holds the state fixed so that the episode can only end by truncation, and returns the step
// at which it is truncated.
int truncation_step(Env& env, const std::vector<double>& fixed_state) {
  env.reset(0);
  for (int step = 1; step <= 100000; ++step) {
    env.restorable()->set_state(fixed_state);
    const StepResult result = env.step(1);
    if (result.terminated) throw std::runtime_error("terminated");
    if (result.truncated) return step;
  }
  return -1;
}

TEST(Registry, EnforcesEachEnvironmentsTimeLimit) {
  EXPECT_EQ(truncation_step(*make_env("CartPole-v1"), {0, 0, 0, 0}), 500);
  EXPECT_EQ(truncation_step(*make_env("CartPole-long"), {0, 0, 0, 0}), 2000);
  EXPECT_EQ(truncation_step(*make_env("Acrobot-v1"), {0, 0, 0, 0}), 500);
  EXPECT_EQ(truncation_step(*make_env("Acrobot-sparse"), {0, 0, 0, 0}), 250);
  EXPECT_EQ(truncation_step(*make_env("MountainCar-v0"), {-0.5, 0}), 200);
  EXPECT_EQ(truncation_step(*make_env("Chain-10"), {2}), 18);
}

TEST(Registry, LeavesDeepSeaToTerminateByItselfAfterNSteps) {
  const auto env = make_env("DeepSea-10");
  env->reset(0);
  for (int step = 1; step <= 10; ++step) {
    const StepResult result = env->step(0);
    EXPECT_EQ(result.terminated, step == 10) << "step " << step;
    EXPECT_FALSE(result.truncated) << "step " << step;
  }
}

TEST(Registry, AcrobotSparsePaysZeroPerStepAndOneHundredAtTheGoal) {
  const auto env = make_env("Acrobot-sparse");
  env->reset(0);
  const StepResult hanging = env->step(1);
  EXPECT_EQ(hanging.reward, 0.0);
  EXPECT_EQ(hanging.info.goal_reached, false);
  env->restorable()->set_state(std::vector<double>{std::numbers::pi, 0, 0, 0});
  const StepResult goal = env->step(1);
  EXPECT_TRUE(goal.terminated);
  EXPECT_EQ(goal.reward, 100.0);
  EXPECT_EQ(goal.info.goal_reached, true);
}

TEST(Registry, EveryEnvironmentButLunarLanderCanRestoreAStateThroughItsWrappers) {
  for (const auto& info : registered_envs()) {
    const std::string name = instance_of(info);
    SCOPED_TRACE(name);
    const auto env = make_env(name);
    ASSERT_EQ(env->restorable() != nullptr, !name.starts_with("LunarLander-"));
    if (!env->restorable()) continue;
    env->reset(0);
    const std::vector<double> start = env->state();
    env->step(0);
    env->restorable()->set_state(start);
    EXPECT_EQ(env->state(), start);
  }
}

TEST(Registry, VariantsTakeTheirBaseEnvironmentsOptions) {
  const auto env = make_env("CartPole-long", {{"sutton_barto_reward", "true"}});
  env->reset(0);
  EXPECT_EQ(env->step(0).reward, 0.0);
  EXPECT_THAT(
      [] {
        make_env("CartPole-long", {{"bogus", "1"}});
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("CartPole-long"), HasSubstr("bogus"))));
}

TEST(Registry, StepBeforeResetIsAnError) {
  const auto env = make_env("MountainCar-v0");
  EXPECT_THAT([&] { env->step(1); }, ThrowsMessage<Error>(HasSubstr("before the first reset")));
}

TEST(Registry, AnUnknownNameIsAnErrorListingTheKnownOnes) {
  EXPECT_THAT([] { make_env("CartPole-v0"); },
              ThrowsMessage<Error>(AllOf(HasSubstr("unknown environment 'CartPole-v0'"),
                                         HasSubstr("CartPole-v1"), HasSubstr("Chain-N"),
                                         HasSubstr("DeepSea-N"))));
}

}  // namespace
}  // namespace hdrl

#include "hdrl/agents/lunar_lander_heuristic.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hdrl/envs/lunar_lander.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr int kNoop = 0, kLeft = 1, kMain = 2, kRight = 3;

// x, y, vx, vy, angle, angular velocity, leg contacts.
Observation observation(float y, float vy, float angle, float spin = 0.0F, bool leg = false) {
  const float contact = leg ? 1.0F : 0.0F;
  return {0.0F, y, 0.0F, vy, angle, spin, contact, contact};
}

TEST(LunarLanderHeuristic, FiresTheMainEngineWhenFallingTooFast) {
  EXPECT_EQ(lunar_lander_heuristic_action(observation(0.2F, -0.8F, 0.0F)), kMain);
}

TEST(LunarLanderHeuristic, CoastsWhenLevelAndDescendingSlowly) {
  EXPECT_EQ(lunar_lander_heuristic_action(observation(0.5F, -0.1F, 0.0F)), kNoop);
}

TEST(LunarLanderHeuristic, TurnsBackTowardUpright) {
  // A positive angle is counter-clockwise; the right engine turns the lander clockwise.
  EXPECT_EQ(lunar_lander_heuristic_action(observation(0.5F, 0.0F, 0.3F)), kRight);
  EXPECT_EQ(lunar_lander_heuristic_action(observation(0.5F, 0.0F, -0.3F)), kLeft);
}

TEST(LunarLanderHeuristic, StopsSteeringOnceALegTouches) {
  EXPECT_EQ(lunar_lander_heuristic_action(observation(0.0F, 0.0F, 0.3F, 0.0F, true)), kNoop);
  EXPECT_EQ(lunar_lander_heuristic_action(observation(0.0F, -0.5F, 0.3F, 0.0F, true)), kMain);
}

TEST(LunarLanderHeuristic, RejectsAnObservationOfTheWrongSize) {
  EXPECT_THAT(
      [] {
        lunar_lander_heuristic_action(Observation{0.0F, 0.0F, 0.0F, 0.0F});
      },
      ThrowsMessage<Error>(HasSubstr("reads 8 observation values, got 4")));
}

// A faithful port on Box2D 2.4.1 averages about 236 with about 91% landings; blocks of 100
// episodes range over 208 to 260. Below 200 the port is wrong somewhere.
TEST(LunarLanderHeuristic, AveragesAtLeastTwoHundredAndLandsInMostOfOneHundredEpisodes) {
  const auto env = make_env("LunarLander-v3");
  LunarLanderHeuristic heuristic;
  const int episodes = 100;
  double total = 0.0;
  int landings = 0;
  Observation observation = env->reset(0);
  for (int episode = 0; episode < episodes; ++episode) {
    StepResult result;
    do {
      result = env->step(heuristic.act(observation));
      total += result.reward;
      observation = result.observation;
    } while (!result.terminated && !result.truncated);
    landings += result.terminated && result.reward == kLunarLanderAtRestReward ? 1 : 0;
    observation = env->reset();
  }
  EXPECT_GE(total / episodes, 200.0);
  EXPECT_GE(landings, 80);
}

}  // namespace
}  // namespace hdrl

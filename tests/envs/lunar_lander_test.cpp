// LunarLander-v3 and LunarLander-sparse. What does not depend on Box2D (the generator's draws,
// the observation's scaling, the reward's arithmetic) is checked exactly; the physics is checked
// by behaviour: free fall, crashing, leaving the screen, coming to rest.

#include "hdrl/envs/lunar_lander.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../support/test_names.hpp"
#include "hdrl/agents/lunar_lander_heuristic.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "lunar_lander_drift.hpp"

namespace hdrl {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kW = 20.0;
constexpr double kH = 400.0 / 30.0;
constexpr double kHelipadY = kH / 4;
constexpr int kNoop = 0, kMain = 2;

// numpy's Generator.uniform(low, high) on one raw 64-bit output.
double uniform_of(std::uint64_t raw, double low, double high) {
  return low + (high - low) * (static_cast<double>(raw >> 11) * 0x1.0p-53);
}

// Gymnasium's shaping term, from the float64 values behind an observation.
double shaping_of(const std::vector<double>& state) {
  const double s0 = (state[0] - kW / 2) / (kW / 2);
  const double s1 = (state[1] - (kHelipadY + 18.0 / 30.0)) / (kH / 2);
  const double s2 = state[3] * (kW / 2) / 50.0;
  const double s3 = state[4] * (kH / 2) / 50.0;
  return -100 * std::sqrt(s0 * s0 + s1 * s1) - 100 * std::sqrt(s2 * s2 + s3 * s3) -
         100 * std::abs(state[2]) + 10 * state[6] + 10 * state[7];
}

struct Ending {
  StepResult last;
  int steps = 0;
};

// Steps with `choose(observation)` until the episode ends.
template <typename Choose>
Ending run_until_done(Env& env, Observation observation, Choose choose, int max_steps = 2000) {
  Ending ending;
  while (ending.steps < max_steps) {
    ending.last = env.step(choose(observation));
    ++ending.steps;
    if (ending.last.terminated || ending.last.truncated) break;
    observation = ending.last.observation;
  }
  return ending;
}

TEST(LunarLander, SeedZerosTerrainStartsWithNumpysFirstThreeDraws) {
  // PCG64(SeedSequence(0))'s first raw outputs, as numpy gives them (tests/core/rng_test.cpp).
  LunarLander env;
  env.reset(0);
  const auto& heights = env.reset_draws().heights;
  EXPECT_EQ(heights[0], uniform_of(11749869230777074271ULL, 0.0, kH / 2));
  EXPECT_EQ(heights[1], uniform_of(4976686463289251617ULL, 0.0, kH / 2));
  EXPECT_EQ(heights[2], uniform_of(755828109848996024ULL, 0.0, kH / 2));
}

TEST(LunarLander, ResetDrawsTwelveHeightsThenThePushInGymnasiumsOrder) {
  for (const std::uint64_t seed : {0U, 1U, 42U}) {
    SCOPED_TRACE(seed);
    LunarLander env;
    env.reset(seed);
    Pcg64 numpy(seed);
    std::array<double, 12> heights{};
    for (double& height : heights) height = numpy.uniform(0.0, kH / 2);
    EXPECT_EQ(env.reset_draws().heights, heights);
    EXPECT_EQ(env.reset_draws().force_x, numpy.uniform(-1000.0, 1000.0));
    EXPECT_EQ(env.reset_draws().force_y, numpy.uniform(-1000.0, 1000.0));
    EXPECT_EQ(env.reset_draws().wind_index, 0);
  }
}

TEST(LunarLander, TerrainIsSmoothedWithAFlatPadAndWrapsAtTheEnds) {
  LunarLander env;
  env.reset(3);
  const auto& draws = env.reset_draws();
  auto height = draws.heights;
  for (int i = 3; i <= 7; ++i) height[i] = kHelipadY;
  EXPECT_EQ(draws.terrain_y[0], 0.33 * (height[11] + height[0] + height[1]));
  EXPECT_EQ(draws.terrain_y[2], 0.33 * (height[1] + height[2] + height[3]));
  EXPECT_EQ(draws.terrain_y[10], 0.33 * (height[9] + height[10] + height[11]));
  for (int i = 4; i <= 6; ++i) {
    EXPECT_EQ(draws.terrain_y[i], 0.33 * (kHelipadY + kHelipadY + kHelipadY)) << i;
  }
}

TEST(LunarLander, WindPhasesAreDrawnAfterThePushAsTwoHalvesOfOneOutput) {
  LunarLander env(LunarLanderConfig{.enable_wind = true});
  env.reset(5);
  Pcg64 numpy(5);
  for (int i = 0; i < 12 + 2; ++i) numpy.next_u64();
  const std::uint64_t phases = numpy.next_u64();
  // numpy's Lemire draw: -9999 + ((u32 * 19998) >> 32), low half first.
  const auto lemire = [](std::uint64_t word) {
    return -9999 + static_cast<std::int64_t>((word & 0xFFFFFFFFU) * 19998U >> 32);
  };
  EXPECT_EQ(env.reset_draws().wind_index, lemire(phases));
  EXPECT_EQ(env.reset_draws().torque_index, lemire(phases >> 32));
}

// The hidden step of reset and every step draw two dispersion values, whatever the action:
// a reset without a seed therefore starts 12 + 2 + 2 + 2n draws into the stream after n steps.
TEST(LunarLander, EveryStepDrawsTwoDispersionValuesWhateverTheAction) {
  const int steps = 7;
  LunarLander env;
  env.reset(11);
  for (int i = 0; i < steps; ++i) env.step(i % 4);
  env.reset();
  Pcg64 numpy(11);
  for (int i = 0; i < 12 + 2 + 2 + 2 * steps; ++i) numpy.next_u64();
  EXPECT_EQ(env.reset_draws().heights[0], numpy.uniform(0.0, kH / 2));
}

TEST(LunarLander, WithWindResetTakesOneMoreOutputForThePhases) {
  LunarLander env(LunarLanderConfig{.enable_wind = true});
  env.reset(11);
  env.reset();
  Pcg64 numpy(11);
  for (int i = 0; i < 12 + 2 + 1 + 2; ++i) numpy.next_u64();
  EXPECT_EQ(env.reset_draws().heights[0], numpy.uniform(0.0, kH / 2));
}

TEST(LunarLander, ObservationIsTheScaledStateRoundedToFloat32) {
  LunarLander env;
  env.reset(2);
  for (int i = 0; i < 30; ++i) {
    const Observation observation = env.step(i % 4).observation;
    const auto state = env.state();
    ASSERT_EQ(observation.size(), 8U);
    EXPECT_EQ(observation[0], static_cast<float>((state[0] - 10.0) / 10.0));
    EXPECT_EQ(observation[1], static_cast<float>((state[1] - (kHelipadY + 0.6)) / (kH / 2)));
    EXPECT_EQ(observation[2], static_cast<float>(state[3] * 10.0 / 50.0));
    EXPECT_EQ(observation[3], static_cast<float>(state[4] * (kH / 2) / 50.0));
    EXPECT_EQ(observation[4], static_cast<float>(state[2]));
    EXPECT_EQ(observation[5], static_cast<float>(20.0 * state[5] / 50.0));
    EXPECT_EQ(observation[6], static_cast<float>(state[6]));
    EXPECT_EQ(observation[7], static_cast<float>(state[7]));
    EXPECT_EQ(env.current_observation(), observation);
  }
}

TEST(LunarLander, RewardIsTheChangeInShapingLessTheFuelBurnt) {
  LunarLander env;
  env.reset(4);
  std::vector<double> before = env.state();
  for (int i = 0; i < 40; ++i) {
    const int action = i % 4;
    const double reward = env.step(action).reward;
    const std::vector<double> after = env.state();
    const double fuel = action == kMain ? 0.30 : (action == kNoop ? 0.0 : 0.03);
    // Near, not equal: the shaping is a difference of sums of about 100, and this file's own
    // arithmetic may be contracted into FMAs (the native build), the environment's is not.
    EXPECT_NEAR(reward, shaping_of(after) - shaping_of(before) - fuel, 1e-9) << "step " << i;
    before = after;
  }
}

TEST(LunarLander, FallsFreelyUnderTheConfiguredGravity) {
  for (const double gravity : {-10.0, -4.0}) {
    SCOPED_TRACE(gravity);
    LunarLander env(LunarLanderConfig{.gravity = gravity});
    env.reset(6);
    // The legs swing out to their limits during the first steps and keep rocking the hull a
    // little, so the fall is measured over a second of flight, not step by step.
    for (int i = 0; i < 10; ++i) env.step(kNoop);
    const std::vector<double> before = env.state();
    const int steps = 50;
    for (int i = 0; i < steps; ++i) env.step(kNoop);
    const std::vector<double> after = env.state();
    EXPECT_NEAR(after[4] - before[4], gravity * steps / 50.0, 0.02 * std::abs(gravity)) << "vy";
    EXPECT_NEAR(after[3], before[3], 0.02) << "vx";
  }
}

TEST(LunarLander, TheMainEngineSlowsTheFall) {
  LunarLander falling, braking;
  falling.reset(8);
  braking.reset(8);
  for (int i = 0; i < 20; ++i) {
    falling.step(kNoop);
    braking.step(kMain);
  }
  EXPECT_GT(braking.state()[4], falling.state()[4] + 1.0);
}

TEST(LunarLander, DroppingWithoutThrustCrashesTheHullForMinusOneHundred) {
  LunarLander env;
  const Ending ending = run_until_done(env, env.reset(0), [](const Observation&) { return kNoop; });
  EXPECT_TRUE(ending.last.terminated);
  EXPECT_EQ(ending.last.reward, -100.0);
  EXPECT_EQ(ending.last.info.landed, false);
  EXPECT_LT(ending.steps, 200);
}

TEST(LunarLander, LeavingTheScreenSidewaysEndsTheEpisodeForMinusOneHundred) {
  LunarLander env;
  // The heuristic, told that the lander is 1.5 half-widths right of where it is, steers for a
  // point beyond the left edge.
  const Ending ending = run_until_done(env, env.reset(0), [](Observation observation) {
    observation[0] += 1.5F;
    return lunar_lander_heuristic_action(observation);
  });
  EXPECT_TRUE(ending.last.terminated);
  EXPECT_EQ(ending.last.reward, -100.0);
  EXPECT_LE(ending.last.observation[0], -1.0F);
  EXPECT_GT(ending.last.observation[1], 0.0F) << "it flew off, well above the ground";
}

TEST(LunarLander, ALandingOnBothLegsComesToRestForPlusOneHundred) {
  LunarLander env;
  const Ending ending = run_until_done(env, env.reset(0), [](const Observation& observation) {
    return lunar_lander_heuristic_action(observation);
  });
  EXPECT_TRUE(ending.last.terminated);
  EXPECT_EQ(ending.last.reward, kLunarLanderAtRestReward);
  EXPECT_EQ(ending.last.info.landed, true);
  // At least one leg's flag: a leg resting on the vertex between two pad edges loses its flag
  // when one of its two contacts ends, as Gymnasium's listener does.
  EXPECT_GE(ending.last.observation[6] + ending.last.observation[7], 1.0F);
  EXPECT_NEAR(ending.last.observation[1], 0.0F, 0.05F) << "legs on the pad";
  EXPECT_LT(std::abs(ending.last.observation[0]), 0.2F) << "on the pad";
  EXPECT_LT(std::abs(ending.last.observation[2]), 1e-2F) << "at rest";
}

TEST(LunarLander, TheSameSeedGivesTheSameTrajectoryBitForBit) {
  const auto first = make_env("LunarLander-v3");
  const auto second = make_env("LunarLander-v3");
  EXPECT_EQ(first->reset(9), second->reset(9));
  Pcg64 actions(1);
  for (int i = 0; i < 600; ++i) {
    const int action = static_cast<int>(actions.integers(0, 4));
    const StepResult a = first->step(action);
    const StepResult b = second->step(action);
    ASSERT_EQ(a.observation, b.observation) << "step " << i;
    ASSERT_EQ(a.reward, b.reward) << "step " << i;
    ASSERT_EQ(a.terminated, b.terminated);
    ASSERT_EQ(first->state(), second->state());
    if (a.terminated || a.truncated) {
      ASSERT_EQ(first->reset(), second->reset());
    }
  }
}

TEST(LunarLander, DifferentSeedsGiveDifferentTerrainAndPush) {
  LunarLander a, b;
  a.reset(1);
  b.reset(2);
  EXPECT_NE(a.reset_draws().terrain_y, b.reset_draws().terrain_y);
  EXPECT_NE(a.reset_draws().force_x, b.reset_draws().force_x);
  EXPECT_NE(a.state(), b.state());
}

TEST(LunarLander, RejectsAnActionOutsideZeroToThreeWithoutDisturbingTheEpisode) {
  const auto env = make_env("LunarLander-v3");
  env->reset(3);
  for (const int action : {-1, 4}) {
    EXPECT_THAT([&] { env->step(action); },
                ThrowsMessage<Error>(HasSubstr("action " + std::to_string(action) +
                                               " is outside LunarLander-v3's action space")));
  }
  const auto untouched = make_env("LunarLander-v3");
  untouched->reset(3);
  EXPECT_EQ(env->step(kMain).observation, untouched->step(kMain).observation);
}

TEST(LunarLander, StateCannotBeSetAndNeedsAReset) {
  LunarLander env;
  EXPECT_EQ(env.restorable(), nullptr);
  EXPECT_THAT([&] { env.state(); }, ThrowsMessage<Error>(HasSubstr("before the first reset")));
  EXPECT_THAT([&] { env.step(0); }, ThrowsMessage<Error>(HasSubstr("before the first reset")));
  env.reset(0);
  const std::vector<double> state = env.state();
  EXPECT_EQ(state.size(), 8U);
  EXPECT_NEAR(state[1], kH, 0.1) << "starts at the top";
}

TEST(LunarLander, ObservationSpaceIsGymnasiumsWidenedBox) {
  const LunarLander env;
  const float two_pi = static_cast<float>(2 * std::numbers::pi);
  EXPECT_EQ(env.observation_space().high,
            (std::vector<float>{2.5F, 2.5F, 10, 10, two_pi, 10, 1, 1}));
  EXPECT_EQ(env.observation_space().low,
            (std::vector<float>{-2.5F, -2.5F, -10, -10, -two_pi, -10, -0.0F, -0.0F}));
  EXPECT_EQ(env.action_space().n, 4);
}

TEST(LunarLander, WindPushesTheLanderOffItsCalmCourse) {
  const auto calm = make_env("LunarLander-v3");
  const auto windy = make_env("LunarLander-v3", {{"enable_wind", "true"}, {"wind_power", "20"}});
  calm->reset(1);
  windy->reset(1);
  // The same terrain and push (the wind's draws come after them)...
  for (int i = 0; i < 30; ++i) {
    calm->step(kNoop);
    windy->step(kNoop);
  }
  // ...but a different drift.
  EXPECT_GT(std::abs(windy->state()[3] - calm->state()[3]), 0.1);
}

struct BadOption {
  EnvOptions options;
  const char* message;
};

// "enable_wind=false turbulence_power=1", as the options would be given on the command line.
std::string options_text(const EnvOptions& options) {
  std::string text;
  for (const auto& [key, value] : options) text += (text.empty() ? "" : " ") + key + "=" + value;
  return text;
}

void PrintTo(const BadOption& option, std::ostream* out) {
  *out << options_text(option.options) << " (expects \"" << option.message << "\")";
}

class LunarLanderOptions : public ::testing::TestWithParam<BadOption> {};

TEST_P(LunarLanderOptions, AreRejectedWithAMessageNamingTheProblem) {
  EXPECT_THAT(
      [] { make_env("LunarLander-v3", GetParam().options); },
      ThrowsMessage<Error>(AllOf(HasSubstr("LunarLander-v3"), HasSubstr(GetParam().message))));
}

INSTANTIATE_TEST_SUITE_P(
    BadOption, LunarLanderOptions,
    ::testing::Values(BadOption{{{"gravity", "-12"}}, "gravity=-12 is not between -12 and 0"},
                      BadOption{{{"gravity", "0"}}, "gravity=0 is not between -12 and 0"},
                      BadOption{{{"gravity", "down"}}, "gravity=down is not a finite number"},
                      BadOption{{{"enable_wind", "yes"}}, "enable_wind=yes is not true or false"},
                      BadOption{{{"wind_power", "5"}}, "wind_power needs enable_wind=true"},
                      BadOption{{{"turbulence_power", "1"}, {"enable_wind", "false"}},
                                "turbulence_power needs enable_wind=true"},
                      BadOption{{{"continuous", "true"}}, "no option 'continuous'"}),
    [](const ::testing::TestParamInfo<BadOption>& option) {
      return testing::camel_case(options_text(option.param.options));
    });

TEST(LunarLanderSparse, PaysNothingInFlightNorForACrash) {
  const auto env = make_env("LunarLander-sparse");
  const Ending ending =
      run_until_done(*env, env->reset(0), [](const Observation&) { return kNoop; });
  EXPECT_TRUE(ending.last.terminated);
  EXPECT_EQ(ending.last.reward, 0.0);
  const auto again = make_env("LunarLander-sparse");
  again->reset(0);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(again->step(i % 4).reward, 0.0);
}

TEST(LunarLanderSparse, PaysOneHundredOnComingToRest) {
  const auto env = make_env("LunarLander-sparse");
  double total = 0.0;
  int landed_steps = 0;
  Observation observation = env->reset(0);
  StepResult result;
  do {
    result = env->step(lunar_lander_heuristic_action(observation));
    total += result.reward;
    ASSERT_TRUE(result.info.landed.has_value()) << "every step says whether it landed";
    landed_steps += *result.info.landed ? 1 : 0;
    observation = result.observation;
  } while (!result.terminated && !result.truncated);
  EXPECT_TRUE(result.terminated);
  EXPECT_EQ(result.reward, 100.0);
  EXPECT_EQ(total, 100.0);
  EXPECT_EQ(result.info.landed, true);
  EXPECT_EQ(landed_steps, 1);
}

TEST(LunarLanderSparse, IsTruncatedAtFiveHundredStepsLikeTheOtherReadingsAndV3AtOneThousand) {
  const std::uint64_t seed = testing::seed_with_a_weak_push();
  for (const auto& [name, limit] : {std::pair{"LunarLander-sparse", 500},
                                    {"LunarLander-sparse-crash", 500},
                                    {"LunarLander-touchdown", 500},
                                    {"LunarLander-delayed", 500},
                                    {"LunarLander-v3", 1000}}) {
    SCOPED_TRACE(name);
    const auto env = make_env(name, testing::kAlmostNoGravity);
    const Ending ending =
        run_until_done(*env, env->reset(seed), [](const Observation&) { return kNoop; });
    EXPECT_TRUE(ending.last.truncated);
    EXPECT_FALSE(ending.last.terminated);
    EXPECT_EQ(ending.steps, limit);
  }
}

}  // namespace
}  // namespace hdrl

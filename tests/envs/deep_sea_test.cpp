#include "hdrl/envs/deep_sea.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/rng.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<int> mapping_of(const DeepSea& env) {
  std::vector<int> mapping;
  for (int row = 0; row < env.size(); ++row) {
    for (int column = 0; column < env.size(); ++column) {
      mapping.push_back(env.right_action(row, column));
    }
  }
  return mapping;
}

class DeepSeaOfSize : public ::testing::TestWithParam<int> {};

// The registered sea is driven by a twin with the same seed that knows the mapping: the two must
// agree on it, and the always-right walk must find the treasure on the last step.
TEST_P(DeepSeaOfSize, AlwaysMovingRightEarnsOneLessTheCostsAndTerminatesAfterNSteps) {
  const int n = GetParam();
  const auto env = make_env("DeepSea-" + std::to_string(n));
  DeepSea twin(n);
  for (const std::uint64_t seed : {0U, 1U, 2U}) {
    SCOPED_TRACE(seed);
    env->reset(seed);
    twin.reset(seed);
    double episode_return = 0.0;
    for (int step = 1; step <= n; ++step) {
      const StepResult result = env->step(twin.right_action(step - 1, step - 1));
      twin.step(twin.right_action(step - 1, step - 1));
      episode_return += result.reward;
      EXPECT_EQ(result.terminated, step == n) << "step " << step;
      EXPECT_FALSE(result.truncated) << "step " << step;
      EXPECT_EQ(result.info.goal_reached, step == n) << "step " << step;
      EXPECT_EQ(result.info.furthest_state, std::min(step, n - 1)) << "step " << step;
    }
    EXPECT_DOUBLE_EQ(episode_return, 0.99);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, DeepSeaOfSize, ::testing::Values(1, 2, 5, 10, 20, 50));

TEST(DeepSea, TheSameSeedDrawsTheSameMappingAndAnotherSeedAnother) {
  DeepSea first(10);
  DeepSea second(10);
  first.reset(7);
  second.reset(7);
  const std::vector<int> mapping = mapping_of(first);
  EXPECT_EQ(mapping_of(second), mapping);
  second.reset(8);
  EXPECT_NE(mapping_of(second), mapping);
  const auto rights = std::count(mapping.begin(), mapping.end(), 1);
  EXPECT_GT(rights, 30) << "one fair coin per cell";
  EXPECT_LT(rights, 70) << "one fair coin per cell";
}

TEST(DeepSea, AResetWithoutASeedKeepsTheMappingAndANewEnvironmentStartsFromSeedZero) {
  DeepSea env(8);
  const std::vector<int> unseeded = mapping_of(env);
  env.reset(0);
  EXPECT_EQ(mapping_of(env), unseeded);
  env.reset(3);
  const std::vector<int> seeded = mapping_of(env);
  env.reset();
  EXPECT_EQ(mapping_of(env), seeded);
}

TEST(DeepSea, OnlyTheMappedRightActionMovesRightAndCostsOneHundredthOverN) {
  DeepSea env(4);
  env.reset(5);
  const int right = env.right_action(0, 0);
  const StepResult moved = env.step(right);
  EXPECT_EQ(moved.reward, -0.01 / 4);
  EXPECT_EQ(env.state(), (std::vector<double>{1, 1}));
  const StepResult back = env.step(1 - env.right_action(1, 1));
  EXPECT_EQ(back.reward, 0.0);
  EXPECT_EQ(env.state(), (std::vector<double>{2, 0}));
  const StepResult clipped = env.step(1 - env.right_action(2, 0));
  EXPECT_EQ(clipped.reward, 0.0);
  EXPECT_EQ(env.state(), (std::vector<double>{3, 0})) << "the left edge holds the column";
  EXPECT_EQ(clipped.info.furthest_state, 1);
}

TEST(DeepSea, MovingLeftFromTheBottomRightCellFindsNoTreasure) {
  DeepSea env(3);
  env.reset(1);
  env.set_state(std::vector<double>{2, 2});
  const StepResult result = env.step(1 - env.right_action(2, 2));
  EXPECT_EQ(result.reward, 0.0);
  EXPECT_TRUE(result.terminated);
  EXPECT_EQ(result.info.goal_reached, false);
}

TEST(DeepSea, ObservesItsCellOneHotRowByRowAndNothingOnceTerminated) {
  DeepSea env(3);
  EXPECT_EQ(env.observation_space().size(), 9U);
  EXPECT_EQ(env.action_space().n, 2);
  EXPECT_EQ(env.reset(2), (Observation{1, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(env.step(env.right_action(0, 0)).observation, (Observation{0, 0, 0, 0, 1, 0, 0, 0, 0}));
  EXPECT_EQ(env.step(1 - env.right_action(1, 1)).observation,
            (Observation{0, 0, 0, 0, 0, 0, 1, 0, 0}));
  const StepResult last = env.step(1 - env.right_action(2, 0));
  EXPECT_TRUE(last.terminated);
  EXPECT_EQ(last.observation, Observation(9, 0.0F));
  EXPECT_EQ(env.current_observation(), Observation(9, 0.0F));
  EXPECT_EQ(env.state(), (std::vector<double>{3, 0}));
}

// A fair coin per step ignores the mapping: it moves right K ~ Binomial(N, 1/2) times, paying
// 0.01 / N each, and finds the treasure (T = 1) only when K = N, with probability p = 2^-N.
// So the return R = T - cK has mean p - 0.005 and variance
// p(1 - p) + c^2 N / 4 - 2c Cov(T, K), with Cov(T, K) = E[TK] - E[T]E[K] = pN / 2.
TEST(DeepSea, ARandomPolicyEarnsTheTreasureChanceLessHalfTheCosts) {
  constexpr int kSize = 6;
  constexpr int kEpisodes = 20000;
  const double p = std::pow(0.5, kSize);
  const double c = 0.01 / kSize;
  const double mean = p - 0.005;
  const double variance = p * (1 - p) + c * c * kSize / 4 - 2 * c * p * kSize / 2;
  const double standard_error = std::sqrt(variance / kEpisodes);

  const auto env = make_env("DeepSea-" + std::to_string(kSize));
  env->reset(11);
  Pcg64 coin(3);
  double total = 0.0;
  int treasures = 0;
  for (int episode = 0; episode < kEpisodes; ++episode) {
    StepResult result;
    do {
      result = env->step(static_cast<int>(coin.integers(0, 2)));
      total += result.reward;
      treasures += result.info.goal_reached.value_or(false) ? 1 : 0;
    } while (!result.terminated);
    env->reset();
  }
  // The tolerance, 4 standard errors (0.0035), is under half the treasure's share p (0.0156):
  // a sea without it would fail.
  EXPECT_NEAR(total / kEpisodes, mean, 4 * standard_error);
  EXPECT_NEAR(treasures, p * kEpisodes, 4 * std::sqrt(p * (1 - p) * kEpisodes));
}

TEST(DeepSea, SetStateAcceptsOnlyACellAWalkCanReach) {
  DeepSea env(4);
  env.reset();
  env.set_state(std::vector<double>{3, 2});
  EXPECT_EQ(env.current_observation()[3 * 4 + 2], 1.0F);
  EXPECT_EQ(env.step(1 - env.right_action(3, 2)).info.furthest_state, 2)
      << "a restored state starts a new record from its column";
  EXPECT_THAT(
      [&] {
        env.set_state(std::vector<double>{1, 2});
      },
      ThrowsMessage<Error>(HasSubstr("a column in 0..row")));
  EXPECT_THROW(env.set_state(std::vector<double>{4, 0}), Error);
  EXPECT_THROW(env.set_state(std::vector<double>{-1, 0}), Error);
  EXPECT_THROW(env.set_state(std::vector<double>{1.5, 0}), Error);
  EXPECT_THROW(env.set_state(std::vector<double>{NAN, 0}), Error);
  EXPECT_THROW(env.set_state(std::vector<double>{1}), Error);
}

TEST(DeepSea, RejectsAnActionOutsideItsSpaceAndAStepAfterTheEnd) {
  DeepSea env(2);
  env.reset();
  EXPECT_THAT([&] { env.step(2); },
              ThrowsMessage<Error>("action 2 is outside DeepSea-2's action space {0, 1}"));
  env.step(0);
  env.step(0);
  EXPECT_THAT([&] { env.step(0); },
              ThrowsMessage<Error>("DeepSea-2: step after the episode terminated"));
  EXPECT_THAT([&] { (void)env.right_action(2, 0); },
              ThrowsMessage<Error>("DeepSea-2 has no cell (2, 0)"));
}

TEST(DeepSeaNames, ANameWithoutAValidSizeIsAClearError) {
  EXPECT_THAT([] { make_env("DeepSea-0"); }, ThrowsMessage<Error>(HasSubstr("1 to 1000, got 0")));
  EXPECT_THAT([] { make_env("DeepSea-1001"); },
              ThrowsMessage<Error>(HasSubstr("1 to 1000, got 1001")));
  EXPECT_THAT([] { make_env("DeepSea-x"); },
              ThrowsMessage<Error>(HasSubstr("'DeepSea-x' is not DeepSea-N")));
  EXPECT_THAT([] { make_env("DeepSea-"); }, ThrowsMessage<Error>(HasSubstr("'DeepSea-'")));
  EXPECT_THROW(make_env("DeepSea-10x"), Error);
  EXPECT_THROW(make_env("DeepSea-99999999999"), Error);
}

TEST(DeepSeaNames, DeepSeaTakesNoOptions) {
  EXPECT_THAT(
      [] {
        make_env("DeepSea-10", {{"deterministic", "false"}});
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("DeepSea-10"), HasSubstr("deterministic"),
                                 HasSubstr("takes no options"))));
}

}  // namespace
}  // namespace hdrl

// reset(seed) draws the initial state as Gymnasium's reset(seed=seed) does, through numpy's
// SeedSequence and PCG64.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "golden_file.hpp"
#include "hdrl/envs/registry.hpp"

namespace hdrl {
namespace {

class ResetDraw : public ::testing::TestWithParam<const char*> {};

TEST_P(ResetDraw, SeededResetGivesTheRecordedInitialStateAndObservation) {
  int checked = 0;
  for (const auto& episode : golden::read_episodes(GetParam())) {
    if (episode.at("init") != "reset") continue;
    const auto name = episode.at("env").get<std::string>();
    SCOPED_TRACE(fmt::format("{} seed {}", name, episode.at("seed").get<int>()));
    const auto env = make_env(name, golden::options_of(episode));
    const Observation observation = env->reset(episode.at("seed").get<std::uint64_t>());
    EXPECT_EQ(env->state(), episode.at("initial_state").get<std::vector<double>>());
    const auto recorded = episode.at("initial_obs").get<std::vector<float>>();
    ASSERT_EQ(observation.size(), recorded.size());
    for (std::size_t i = 0; i < recorded.size(); ++i) {
      if (name == "Acrobot-v1") {
        // numpy's own float32 trig may differ by one ulp here (golden README).
        EXPECT_LE(std::abs(observation[i] - recorded[i]),
                  std::abs(std::nextafter(recorded[i], INFINITY) - recorded[i]))
            << "obs[" << i << "]";
      } else {
        EXPECT_EQ(observation[i], recorded[i]) << "obs[" << i << "]";
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Files, ResetDraw,
                         ::testing::Values("cartpole.jsonl", "acrobot.jsonl", "mountaincar.jsonl",
                                           "variants.jsonl"),
                         golden::test_name);

TEST(ResetDraw, ResetWithoutSeedContinuesTheGenerator) {
  const auto seeded = make_env("CartPole-v1");
  const Observation first = seeded->reset(7);
  const Observation second = seeded->reset();
  EXPECT_NE(first, second);
  const auto again = make_env("CartPole-v1");
  EXPECT_EQ(again->reset(7), first);
  EXPECT_EQ(again->reset(), second);
}

TEST(ResetDraw, FirstResetWithoutSeedUsesSeedZero) {
  const auto unseeded = make_env("Acrobot-v1");
  const auto seeded = make_env("Acrobot-v1");
  EXPECT_EQ(unseeded->reset(), seeded->reset(0));
  EXPECT_EQ(unseeded->state(), seeded->state());
}

}  // namespace
}  // namespace hdrl

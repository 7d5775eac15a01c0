// The paper's sparse LunarLander task read four ways beside LunarLander-v3: every reading flies
// the same episode for the same seed and actions (the touchdown reading ends it sooner), and pays
// what its reading says.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "hdrl/agents/lunar_lander_heuristic.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/rng.hpp"
#include "lunar_lander_drift.hpp"

namespace hdrl {
namespace {

constexpr int kNoop = 0;

using Policy = std::function<int(const Observation&)>;

struct Episode {
  std::vector<int> actions;
  std::vector<StepResult> steps;
  const StepResult& last() const { return steps.back(); }
};

// One episode from reset(seed) until it terminates or is truncated.
Episode fly(const std::string& env_name, std::uint64_t seed, const Policy& policy,
            const EnvOptions& options = {}) {
  const auto env = make_env(env_name, options);
  Observation observation = env->reset(seed);
  Episode episode;
  do {
    episode.actions.push_back(policy(observation));
    episode.steps.push_back(env->step(episode.actions.back()));
    observation = episode.steps.back().observation;
  } while (!episode.last().terminated && !episode.last().truncated);
  return episode;
}

// The same actions again, on another reading, as far as they go or the episode lasts.
Episode replay(const std::string& env_name, std::uint64_t seed, const std::vector<int>& actions,
               const EnvOptions& options = {}) {
  std::size_t next = 0;
  return fly(
      env_name, seed, [&](const Observation&) { return actions.at(next++); }, options);
}

int heuristic(const Observation& observation) { return lunar_lander_heuristic_action(observation); }
int no_op(const Observation&) { return kNoop; }
// The heuristic, told that the lander is 1.5 half-widths right of where it is, steers for a
// point beyond the left edge.
int off_screen(Observation observation) {
  observation[0] += 1.5F;
  return lunar_lander_heuristic_action(observation);
}

Policy random_actions(std::uint64_t seed) {
  return [generator = Pcg64(seed)](const Observation&) mutable {
    return static_cast<int>(generator.integers(0, 4));
  };
}

std::vector<double> rewards_of(const Episode& episode) {
  std::vector<double> rewards;
  for (const StepResult& step : episode.steps) rewards.push_back(step.reward);
  return rewards;
}

// 0 on every step but the last, which pays `last`.
std::vector<double> paid_at_the_end(std::size_t steps, double last) {
  std::vector<double> rewards(steps, 0.0);
  rewards.back() = last;
  return rewards;
}

// The return of `steps`, added in double in step order.
double return_of(std::span<const StepResult> steps) {
  double total = 0.0;
  for (const StepResult& step : steps) total += step.reward;
  return total;
}

TEST(LunarLanderSparseCrash, PaysOneHundredForTheHeuristicsLandingAndNothingBefore) {
  const Episode episode = fly("LunarLander-sparse-crash", 0, heuristic);
  EXPECT_TRUE(episode.last().terminated);
  EXPECT_EQ(episode.last().info.landed, true);
  EXPECT_EQ(episode.last().info.crashed, false);
  EXPECT_EQ(rewards_of(episode), paid_at_the_end(episode.steps.size(), 100.0));
}

TEST(LunarLanderSparseCrash, PaysMinusOneHundredForAFreeFallCrashAndNothingBefore) {
  const Episode episode = fly("LunarLander-sparse-crash", 0, no_op);
  EXPECT_TRUE(episode.last().terminated);
  EXPECT_EQ(episode.last().info.crashed, true);
  EXPECT_EQ(episode.last().info.landed, false);
  EXPECT_EQ(rewards_of(episode), paid_at_the_end(episode.steps.size(), -100.0));
  for (std::size_t i = 0; i + 1 < episode.steps.size(); ++i) {
    EXPECT_EQ(episode.steps[i].info.crashed, false) << "step " << i;
  }
}

TEST(LunarLanderSparseCrash, PaysMinusOneHundredForLeavingTheScreenWhichIsNoCrash) {
  const Episode episode = fly("LunarLander-sparse-crash", 0, off_screen);
  EXPECT_TRUE(episode.last().terminated);
  EXPECT_LE(episode.last().observation[0], -1.0F);
  EXPECT_EQ(episode.last().info.crashed, false);
  EXPECT_EQ(episode.last().info.landed, false);
  EXPECT_EQ(rewards_of(episode), paid_at_the_end(episode.steps.size(), -100.0));
}

TEST(LunarLanderSparseCrash, PaysLunarLanderV3sTerminalRewardOnlyOnTheTerminatingStep) {
  for (const std::uint64_t seed : {1U, 2U, 3U}) {
    SCOPED_TRACE(seed);
    const Episode v3 = fly("LunarLander-v3", seed, random_actions(seed));
    ASSERT_TRUE(v3.last().terminated) << "a random flight ends well before 500 steps";
    const Episode episode = replay("LunarLander-sparse-crash", seed, v3.actions);
    EXPECT_EQ(rewards_of(episode), paid_at_the_end(v3.steps.size(), v3.last().reward));
  }
}

TEST(LunarLanderDelayed, PaysLunarLanderV3sWholeReturnOnTheLastStepOnly) {
  const std::vector<std::pair<const char*, Policy>> policies{{"landing", heuristic},
                                                             {"crash", no_op},
                                                             {"off screen", off_screen},
                                                             {"random", random_actions(7)}};
  for (const auto& [what, policy] : policies) {
    SCOPED_TRACE(what);
    const Episode v3 = fly("LunarLander-v3", 0, policy);
    ASSERT_LT(v3.steps.size(), 500U) << "it ends before LunarLander-delayed's time limit";
    const Episode delayed = replay("LunarLander-delayed", 0, v3.actions);
    EXPECT_TRUE(delayed.last().terminated);
    EXPECT_EQ(rewards_of(delayed), paid_at_the_end(v3.steps.size(), return_of(v3.steps)));
    EXPECT_EQ(delayed.last().info.landed, v3.last().info.landed);
    EXPECT_EQ(delayed.last().info.crashed, v3.last().info.crashed);
  }
}

TEST(LunarLanderDelayed, PaysOnTheStepTheTimeLimitTruncates) {
  const std::uint64_t seed = testing::seed_with_a_weak_push();
  const Episode delayed = fly("LunarLander-delayed", seed, no_op, testing::kAlmostNoGravity);
  ASSERT_EQ(delayed.steps.size(), 500U);
  EXPECT_TRUE(delayed.last().truncated);
  EXPECT_FALSE(delayed.last().terminated);
  const Episode v3 = fly("LunarLander-v3", seed, no_op, testing::kAlmostNoGravity);
  ASSERT_GT(v3.steps.size(), 500U) << "v3 flies on towards its own limit";
  const double v3_first_500 = return_of(std::span(v3.steps).first(500));
  EXPECT_NE(v3_first_500, 0.0) << "the drift itself pays";
  EXPECT_EQ(rewards_of(delayed), paid_at_the_end(500, v3_first_500));
}

// The first step of v3's episode on which the lander comes to rest, or has both legs on the
// ground and flies on; none if there is no such step.
std::optional<std::size_t> first_touchdown(const Episode& v3) {
  for (std::size_t i = 0; i < v3.steps.size(); ++i) {
    const StepResult& step = v3.steps[i];
    const bool both_legs = step.observation[6] == 1.0F && step.observation[7] == 1.0F;
    if (step.info.landed == true || (both_legs && !step.terminated)) return i;
  }
  return std::nullopt;
}

TEST(LunarLanderTouchdown, PaysOneHundredOnTheStepBothLegsTouchAndEndsTheEpisodeThere) {
  for (const std::uint64_t seed : {0U, 2U, 3U}) {
    SCOPED_TRACE(seed);
    const Episode v3 = fly("LunarLander-v3", seed, heuristic);
    const std::optional<std::size_t> touchdown = first_touchdown(v3);
    ASSERT_TRUE(touchdown) << "the heuristic lands";
    ASSERT_LT(*touchdown + 1, v3.steps.size()) << "and v3's episode goes on to come to rest";
    const Episode episode = replay("LunarLander-touchdown", seed, v3.actions);
    ASSERT_EQ(episode.steps.size(), *touchdown + 1);
    EXPECT_TRUE(episode.last().terminated);
    EXPECT_EQ(rewards_of(episode), paid_at_the_end(episode.steps.size(), 100.0));
    EXPECT_EQ(episode.last().observation, v3.steps[*touchdown].observation);
    EXPECT_EQ(episode.last().info.landed, false) << "touching down is not yet coming to rest";
  }
}

TEST(LunarLanderTouchdown, PaysNothingForACrashOrLeavingTheScreenWithoutATouchdown) {
  for (const auto& [what, seed, policy] :
       std::vector<std::tuple<const char*, std::uint64_t, Policy>>{
           {"off screen", 0, off_screen}, {"random", 2, random_actions(2)}}) {
    SCOPED_TRACE(what);
    const Episode v3 = fly("LunarLander-v3", seed, policy);
    ASSERT_FALSE(first_touchdown(v3)) << "a flight that never touches down on both legs";
    ASSERT_TRUE(v3.last().terminated);
    ASSERT_NE(v3.last().info.landed, true);
    const Episode episode = replay("LunarLander-touchdown", seed, v3.actions);
    EXPECT_EQ(episode.steps.size(), v3.steps.size());
    EXPECT_TRUE(episode.last().terminated);
    EXPECT_EQ(rewards_of(episode), std::vector<double>(v3.steps.size(), 0.0));
    EXPECT_EQ(episode.last().info.crashed, v3.last().info.crashed);
  }
}

TEST(LunarLanderReadings, FlyLunarLanderV3sEpisodeForTheSameSeedAndActions) {
  for (const std::uint64_t seed : {0U, 4U}) {
    for (const auto& [what, policy] : std::vector<std::pair<const char*, Policy>>{
             {"landing", heuristic}, {"random", random_actions(seed)}}) {
      SCOPED_TRACE(std::string(what) + ", seed " + std::to_string(seed));
      const Episode v3 = fly("LunarLander-v3", seed, policy);
      for (const char* reading :
           {"LunarLander-sparse", "LunarLander-sparse-crash", "LunarLander-delayed"}) {
        SCOPED_TRACE(reading);
        const Episode episode = replay(reading, seed, v3.actions);
        ASSERT_EQ(episode.steps.size(), std::min<std::size_t>(v3.steps.size(), 500));
        for (std::size_t i = 0; i < episode.steps.size(); ++i) {
          const StepResult& step = episode.steps[i];
          ASSERT_EQ(step.observation, v3.steps[i].observation) << "step " << i;
          ASSERT_EQ(step.terminated, v3.steps[i].terminated) << "step " << i;
          ASSERT_EQ(step.info.landed, v3.steps[i].info.landed) << "step " << i;
          ASSERT_EQ(step.info.crashed, v3.steps[i].info.crashed) << "step " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace hdrl

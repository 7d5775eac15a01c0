// Same config and seed, same episodes, bit for bit, for every DQN algorithm (one thread).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/test_names.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/train_loop.hpp"

namespace hdrl {
namespace {

std::vector<long long> episode_lengths(const std::string& algorithm, std::uint64_t seed) {
  auto env = make_env("CartPole-v1");
  Config config = preset_for(algorithm);
  apply_task_defaults(config, "CartPole-v1", algorithm);
  config.hidden_sizes = {32, 32};  // repeatability does not depend on the width
  // 600 steps: past the first minibatch and several target copies.
  auto agent = make_agent(algorithm, config, 4, 2, seed);
  std::vector<long long> lengths;
  run_training(*env, *agent, {.steps = 600}, seed,
               [&](const EpisodeRecord& e) { lengths.push_back(e.length); });
  return lengths;
}

class DqnDeterminism : public ::testing::TestWithParam<std::string> {};

TEST_P(DqnDeterminism, SameSeedGivesIdenticalEpisodes) {
  const auto first = episode_lengths(GetParam(), 3);
  ASSERT_GT(first.size(), 5U);
  EXPECT_EQ(first, episode_lengths(GetParam(), 3));
}

TEST_P(DqnDeterminism, AnotherSeedGivesOtherEpisodes) {
  EXPECT_NE(episode_lengths(GetParam(), 3), episode_lengths(GetParam(), 4));
}

INSTANTIATE_TEST_SUITE_P(DqnAlgorithms, DqnDeterminism, ::testing::Values("ddqn", "tdqn", "bdqn"),
                         testing::CamelCaseName());

}  // namespace
}  // namespace hdrl

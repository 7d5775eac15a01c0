// Same config and seed, same episodes, bit for bit, for every HDC algorithm.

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

std::vector<EpisodeRecord> train(const std::string& algorithm, std::uint64_t seed) {
  auto env = make_env("CartPole-v1");
  Config config = preset_for(algorithm);
  apply_task_defaults(config, "CartPole-v1", algorithm);
  config.dim = 512;
  auto agent = make_agent(algorithm, config, 4, 2, seed);
  std::vector<EpisodeRecord> episodes;
  run_training(*env, *agent, {.steps = 3000}, seed,
               [&](const EpisodeRecord& e) { episodes.push_back(e); });
  return episodes;
}

class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, SameSeedGivesIdenticalEpisodes) {
  const auto first = train(GetParam(), 3);
  const auto second = train(GetParam(), 3);
  ASSERT_GT(first.size(), 5U);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].episode_return, second[i].episode_return) << "episode " << i + 1;
    EXPECT_EQ(first[i].length, second[i].length) << "episode " << i + 1;
  }
}

TEST_P(Determinism, AnotherSeedGivesOtherEpisodes) {
  const auto first = train(GetParam(), 3);
  const auto other = train(GetParam(), 4);
  std::vector<long long> first_lengths;
  std::vector<long long> other_lengths;
  for (const auto& e : first) first_lengths.push_back(e.length);
  for (const auto& e : other) other_lengths.push_back(e.length);
  EXPECT_NE(first_lengths, other_lengths);
}

INSTANTIATE_TEST_SUITE_P(HdcAlgorithms, Determinism, ::testing::Values("qhd", "tqhd", "bqhd"),
                         testing::CamelCaseName());

}  // namespace
}  // namespace hdrl

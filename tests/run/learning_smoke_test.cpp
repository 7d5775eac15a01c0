// BQHD with CartPole's defaults learns to balance within a bounded number of episodes.

#include <gtest/gtest.h>

#include <cstdint>

#include "../support/cartpole_learning.hpp"

namespace hdrl {
namespace {

TEST(LearningSmoke, BqhdReachesAMovingAverageOf195OnCartPole) {
  constexpr long long kEpisodeBudget = 300;
  constexpr std::uint64_t kSeed = 0;
  const auto run = testing::learn_cartpole("bqhd", kSeed, kEpisodeBudget);
  EXPECT_GT(run.solved_at, 0) << run;
}

}  // namespace
}  // namespace hdrl

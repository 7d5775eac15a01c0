// Table 1's switches (docs/method.md §5). pre_encode, batch_encode and stacked change how fast the
// agent runs, never what it learns; mask_draw = episode changes which transitions each sub-model
// trains on, in a way that can be read off the replay buffer.

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/agents/hdc_agent.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/run/task_defaults.hpp"
#include "hdrl/run/train_loop.hpp"

namespace hdrl {
namespace {

constexpr std::uint64_t kSeed = 11;

// A short BQHD run on CartPole with p = 0.5, so that masks matter, and some random actions, so
// that pre-encoding meets states that were not encoded to act.
Config short_run_config() {
  Config config = preset_for("bqhd");
  apply_task_defaults(config, "CartPole-v1", "bqhd");
  config.dim = 256;
  config.ensemble_size = 4;
  config.batch_size = 8;
  config.mask_prob = 0.5;
  config.epsilon_start = 0.2;
  config.epsilon_min = 0.2;
  config.target_sync = 50;
  return config;
}

struct RunResult {
  std::vector<double> returns;
  RowMatrix weights;
  RowMatrix target_weights;
  long long updates = 0;
};

RunResult run(const std::function<void(Config&)>& change) {
  Config config = short_run_config();
  change(config);
  auto env = make_env("CartPole-v1");
  HdcAgent agent(config, 4, 2, kSeed);
  RunResult result;
  run_training(*env, agent, {.steps = 600}, kSeed,
               [&](const EpisodeRecord& e) { result.returns.push_back(e.episode_return); });
  result.weights = agent.ensemble().weights();
  result.target_weights = agent.ensemble().target_weights();
  result.updates = agent.updates();
  return result;
}

// Float rounding differs between one batched product and many small ones; anything beyond a
// few units in the last place of the weights is a different computation.
void expect_same_learning(const RunResult& expected, const RunResult& actual) {
  ASSERT_GT(expected.returns.size(), 5U);
  EXPECT_EQ(actual.returns, expected.returns);
  EXPECT_EQ(actual.updates, expected.updates);
  const float scale = expected.weights.cwiseAbs().maxCoeff();
  EXPECT_LE((actual.weights - expected.weights).cwiseAbs().maxCoeff(), 1e-5F * scale);
  EXPECT_LE((actual.target_weights - expected.target_weights).cwiseAbs().maxCoeff(), 1e-5F * scale);
}

const RunResult& default_run() {
  static const RunResult result = run([](Config&) {});
  return result;
}

TEST(HdcAgentSwitches, TheShortRunTrainsEverySubModel) {
  // Guards the tests below against comparing two runs that learned nothing.
  const HdcAgent untrained(short_run_config(), 4, 2, kSeed);
  const RowMatrix& initial = untrained.ensemble().weights();
  const RunResult& trained = default_run();
  EXPECT_GT(trained.updates, 500);
  for (Eigen::Index r = 0; r < initial.rows(); ++r) {
    EXPECT_NE(trained.weights.row(r), initial.row(r)) << "row " << r;
  }
}

TEST(HdcAgentSwitches, PreEncodingLearnsWhatReEncodingLearns) {
  expect_same_learning(default_run(), run([](Config& c) { c.pre_encode = true; }));
}

// With a target over several steps the bootstrap's features are a later transition's s'.
TEST(HdcAgentSwitches, PreEncodingLearnsWhatReEncodingLearnsWithTargetsOverSeveralSteps) {
  const auto three_steps = [](Config& c) { c.n_step = 3; };
  const RunResult re_encoded = run(three_steps);
  EXPECT_NE(re_encoded.weights, default_run().weights);
  expect_same_learning(re_encoded, run([&](Config& c) {
                         three_steps(c);
                         c.pre_encode = true;
                       }));
}

TEST(HdcAgentSwitches, EncodingOneStateAtATimeLearnsWhatBatchedEncodingLearns) {
  expect_same_learning(default_run(), run([](Config& c) { c.batch_encode = false; }));
}

TEST(HdcAgentSwitches, SeparateSubModelsLearnWhatTheStackedEnsembleLearns) {
  expect_same_learning(default_run(), run([](Config& c) { c.stacked = false; }));
}

TEST(HdcAgentSwitches, AllSpeedSwitchesTogetherLearnWhatTheDefaultLearns) {
  expect_same_learning(default_run(), run([](Config& c) {
                         c.pre_encode = true;
                         c.batch_encode = false;
                         c.stacked = false;
                       }));
}

TEST(HdcAgentSwitches, PerEpisodeMasksTrainOnOtherTransitions) {
  // Not a speed switch: each sub-model keeps other transitions, so it learns something else.
  const RunResult episode = run([](Config& c) { c.mask_draw = MaskDraw::per_episode; });
  EXPECT_NE(episode.weights, default_run().weights);
}

// Transitions fed straight to observe(), as a caller without act() would: pre-encoding must
// encode what act() did not, and the s' of an episode's last step is never the next state.
void feed_episodes(HdcAgent& agent, int episodes, int length) {
  for (int e = 0; e < episodes; ++e) {
    agent.on_episode_start();
    for (int t = 0; t < length; ++t) {
      const float x = 0.1F * static_cast<float>(e) + 0.01F * static_cast<float>(t);
      const std::vector<float> state{x, -x, 0.5F * x, 0.02F};
      const std::vector<float> next{x + 0.01F, -x - 0.01F, 0.5F * x + 0.005F, 0.02F};
      agent.observe({state, (e + t) % 2, 1.0, next, t == length - 1, false});
    }
    agent.on_episode_end();
  }
}

TEST(HdcAgentSwitches, PreEncodingNeedsNoActBeforeObserve) {
  Config config = short_run_config();
  HdcAgent reference(config, 4, 2, kSeed);
  config.pre_encode = true;
  HdcAgent pre_encoding(config, 4, 2, kSeed);
  feed_episodes(reference, 6, 15);
  feed_episodes(pre_encoding, 6, 15);
  ASSERT_GT(reference.updates(), 50);
  const float scale = reference.ensemble().weights().cwiseAbs().maxCoeff();
  EXPECT_LE(
      (pre_encoding.ensemble().weights() - reference.ensemble().weights()).cwiseAbs().maxCoeff(),
      1e-5F * scale);
}

// Each stored mask as the bits of one integer (k <= 64), in storage order.
std::vector<std::uint64_t> stored_masks(const HdcAgent& agent) {
  std::vector<std::uint64_t> masks;
  for (int i = 0; i < agent.replay().size(); ++i) {
    std::uint64_t bits = 0;
    for (const auto bit : agent.replay().mask(i)) bits = (bits << 1U) | bit;
    masks.push_back(bits);
  }
  return masks;
}

TEST(HdcAgentSwitches, PerEpisodeMasksAreSharedWithinAnEpisodeAndRedrawnBetweenEpisodes) {
  Config config = short_run_config();
  config.ensemble_size = 10;
  config.mask_draw = MaskDraw::per_episode;
  HdcAgent agent(config, 4, 2, kSeed);
  constexpr int kEpisodes = 12;
  constexpr int kLength = 7;
  feed_episodes(agent, kEpisodes, kLength);
  const auto masks = stored_masks(agent);
  ASSERT_EQ(masks.size(), std::size_t{kEpisodes * kLength});
  std::set<std::uint64_t> per_episode;
  for (int e = 0; e < kEpisodes; ++e) {
    const std::uint64_t first = masks[static_cast<std::size_t>(e * kLength)];
    for (int t = 1; t < kLength; ++t) {
      EXPECT_EQ(masks[static_cast<std::size_t>(e * kLength + t)], first)
          << "episode " << e << ", step " << t;
    }
    per_episode.insert(first);
  }
  EXPECT_GT(per_episode.size(), std::size_t{kEpisodes / 2});
}

TEST(HdcAgentSwitches, PerStepMasksDifferWithinAnEpisode) {
  Config config = short_run_config();
  config.ensemble_size = 10;
  HdcAgent agent(config, 4, 2, kSeed);
  feed_episodes(agent, 1, 20);
  const auto masks = stored_masks(agent);
  EXPECT_GT(std::set<std::uint64_t>(masks.begin(), masks.end()).size(), 10U);
}

TEST(HdcAgentSwitches, PerEpisodeMasksAreAllOnesWhenMaskProbIsOne) {
  Config config = short_run_config();
  config.mask_prob = 1.0;
  config.mask_draw = MaskDraw::per_episode;
  HdcAgent agent(config, 4, 2, kSeed);
  feed_episodes(agent, 3, 5);
  for (const auto bits : stored_masks(agent)) EXPECT_EQ(bits, (1U << 4U) - 1U);
}

}  // namespace
}  // namespace hdrl

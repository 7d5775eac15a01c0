// Every recorded Gymnasium episode, replayed through run_rollout (the code path of
// `hdrl rollout`), must reproduce every observation, state, reward and flag.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "golden_file.hpp"
#include "hdrl/envs/rollout.hpp"

namespace hdrl {
namespace {

using nlohmann::json;

bool states_agree(double computed, double golden) {
  return std::abs(computed - golden) <= 1e-12 * std::max(1.0, std::abs(golden));
}

// numpy computes Acrobot's reset observation with its own float32 trig, which can differ from
// the float64-then-cast result by one float32 ulp (golden README, "Smaller caveats").
bool within_one_float_ulp(float computed, float golden) {
  return computed == golden || computed == std::nextafter(golden, INFINITY) ||
         computed == std::nextafter(golden, -INFINITY);
}

// The first difference between a replay and its recording, or "" when they agree.
std::string first_difference(const json& replay, const json& recorded) {
  const bool acrobot = recorded.at("env") == "Acrobot-v1";
  const auto& initial_state = recorded.at("initial_state");
  for (std::size_t i = 0; i < initial_state.size(); ++i) {
    if (replay.at("initial_state").at(i).get<double>() != initial_state.at(i).get<double>()) {
      return fmt::format("initial_state[{}]: {} != {}", i, replay["initial_state"][i].dump(),
                         initial_state[i].dump());
    }
  }
  if (recorded.contains("initial_obs")) {
    const auto& initial_obs = recorded.at("initial_obs");
    for (std::size_t i = 0; i < initial_obs.size(); ++i) {
      const auto computed = replay.at("initial_obs").at(i).get<float>();
      const auto golden = initial_obs.at(i).get<float>();
      if (acrobot ? !within_one_float_ulp(computed, golden) : computed != golden) {
        return fmt::format("initial_obs[{}]: {} != {}", i, computed, golden);
      }
    }
  }
  const auto& steps = recorded.at("steps");
  if (replay.at("steps").size() != steps.size()) {
    return fmt::format("{} steps replayed, {} recorded", replay["steps"].size(), steps.size());
  }
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto& ours = replay["steps"][k];
    const auto& theirs = steps[k];
    for (std::size_t i = 0; i < theirs.at("obs").size(); ++i) {
      if (ours.at("obs").at(i).get<float>() != theirs["obs"][i].get<float>()) {
        return fmt::format("step {} obs[{}]: {} != {}", k + 1, i, ours["obs"][i].dump(),
                           theirs["obs"][i].dump());
      }
    }
    for (std::size_t i = 0; i < theirs.at("state").size(); ++i) {
      if (!states_agree(ours.at("state").at(i).get<double>(), theirs["state"][i].get<double>())) {
        return fmt::format("step {} state[{}]: {} != {}", k + 1, i, ours["state"][i].dump(),
                           theirs["state"][i].dump());
      }
    }
    for (const char* field : {"reward", "terminated", "truncated"}) {
      if (ours.at(field) != theirs.at(field)) {
        return fmt::format("step {} {}: {} != {}", k + 1, field, ours[field].dump(),
                           theirs[field].dump());
      }
    }
  }
  return "";
}

json replay(const json& episode) {
  json input = episode;
  // An episode that began with reset(seed) is replayed from the seed alone, so that the reset
  // draw itself is checked against the recorded initial state.
  if (episode.at("init") == "reset") input.erase("initial_state");
  std::istringstream in(input.dump());
  std::ostringstream out;
  run_rollout(episode.at("env").get<std::string>(), golden::options_of(episode), in, out);
  return json::parse(out.str());
}

class GoldenReplay : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenReplay, ReproducesEveryRecordedStepOfEveryEpisode) {
  const auto episodes = golden::read_episodes(GetParam());
  ASSERT_EQ(episodes.size(), 10U);
  for (const auto& episode : episodes) {
    SCOPED_TRACE(fmt::format("{} seed {}", episode.at("env").get<std::string>(),
                             episode.at("seed").get<int>()));
    EXPECT_EQ(first_difference(replay(episode), episode), "");
  }
}

TEST_P(GoldenReplay, WritesStatesThatReadBackAsTheRecordedDoublesExactly) {
  // The tolerance above allows for another libm; with glibc's the port is bit-exact.
#ifndef __GLIBC__
  GTEST_SKIP() << "bit-exactness is only expected with glibc's libm";
#endif
  const auto episodes = golden::read_episodes(GetParam());
  std::size_t inexact = 0;
  std::size_t total = 0;
  for (const auto& episode : episodes) {
    const json ours = replay(episode);
    for (std::size_t k = 0; k < episode.at("steps").size(); ++k) {
      const auto& state = episode["steps"][k]["state"];
      for (std::size_t i = 0; i < state.size(); ++i, ++total) {
        if (ours["steps"][k]["state"][i].get<double>() != state[i].get<double>()) ++inexact;
      }
    }
  }
  EXPECT_GT(total, 0U);
  EXPECT_EQ(inexact, 0U) << "of " << total << " state values";
}

INSTANTIATE_TEST_SUITE_P(Files, GoldenReplay,
                         ::testing::Values("cartpole.jsonl", "cartpole_setstate.jsonl",
                                           "acrobot.jsonl", "mountaincar.jsonl", "variants.jsonl"),
                         golden::test_name);

}  // namespace
}  // namespace hdrl

// A checkpoint's body, damaged past its checksum, read and loaded into an agent and an
// environment made as the saved ones were: each step returns or throws hdrl::Error, and an
// agent whose loading failed is thrown away, never used.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "hdrl/agents/algorithms.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/error.hpp"
#include "hdrl/run/training_checkpoint.hpp"
#include "patched.hpp"

namespace {

hdrl::Config small_bqhd() {
  hdrl::Config config = hdrl::preset_for("bqhd");
  config.dim = 16;
  config.ensemble_size = 3;
  config.batch_size = 4;
  config.replay_capacity = 64;
  config.mask_prob = 0.5;
  return config;
}

std::unique_ptr<hdrl::Agent> small_agent() {
  return hdrl::make_agent("bqhd", small_bqhd(), 4, 2, 1);
}

// A run of a few CartPole episodes, saved between two of them.
hdrl::CheckpointContents saved_run() {
  auto env = hdrl::make_env("CartPole-v1");
  auto agent = small_agent();
  const hdrl::RunTotals totals = hdrl::run_training(*env, *agent, {.episodes = 3}, 1, nullptr);
  return hdrl::training_checkpoint_contents(nlohmann::json::object(), false,
                                            {.totals = totals, .recent_returns = {20.0, 15.0}},
                                            *agent, *env, nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hdrl::CheckpointContents valid = saved_run();
  hdrl::CheckpointContents damaged = valid;
  damaged.body = hdrl::fuzzing::raw_or_patched(data, size, valid.body);
  try {
    const hdrl::TrainingCheckpoint checkpoint =
        hdrl::parse_training_checkpoint(damaged, "fuzzed checkpoint");
    auto agent = small_agent();
    hdrl::restore_agent(checkpoint, *agent);
    auto env = hdrl::make_env("CartPole-v1");
    hdrl::restore_environments(checkpoint, 1, *env, nullptr);
    // A loaded agent acts: whatever loaded must be usable.
    agent->act(std::vector<float>{0.0F, 0.0F, 0.0F, 0.0F});
  } catch (const hdrl::Error&) {
  }
  return 0;
}

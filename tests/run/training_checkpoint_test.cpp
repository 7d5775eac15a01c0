// A run saved between two episodes and continued in a new agent and new environments records
// what the run would have recorded had it never stopped, for every algorithm; state of another
// shape is refused by name.

#include "hdrl/run/training_checkpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/test_names.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/run/task_defaults.hpp"

namespace hdrl {
namespace {

using testing::error_of;
using ::testing::HasSubstr;

constexpr std::uint64_t kSeed = 5;
constexpr long long kEpisodes = 14;
constexpr long long kSavedAfter = 6;
const TrainingPlan kPlan{.episodes = kEpisodes,
                         .evaluation = EvaluationPlan{.every_steps = 40, .episodes = 2}};

bool is_dqn(const std::string& algorithm) { return algorithm.ends_with("dqn"); }

// Small enough for a test; the sizes do not change what a checkpoint must keep.
Config small_config(const std::string& algorithm) {
  Config config = preset_for(algorithm);
  apply_task_defaults(config, "CartPole-v1", algorithm);
  config.dim = 256;
  config.hidden_sizes = {16, 16};
  config.batch_size = 8;
  config.mask_prob = 0.5;  // masks and their generator are part of what is saved
  config.n_step = 3;       // and where the replay's episodes start
  return config;
}

std::unique_ptr<Agent> agent_for(const std::string& algorithm, const Config& config) {
  return make_agent(algorithm, config, 4, 2, kSeed);
}

class TrainingCheckpointTest : public testing::ScratchDirectoryTest,
                               public ::testing::WithParamInterface<std::string> {
 protected:
  std::string csv(const std::string& run, const char* file) const {
    return without_wall_time(read(dir_ / run / file));
  }

  // The whole run, uninterrupted.
  RunState run_whole() {
    auto env = make_env("CartPole-v1");
    auto evaluation_env = make_env("CartPole-v1");
    auto agent = agent_for(GetParam(), small_config(GetParam()));
    RunRecorder recorder(out("whole"), false);
    return train_and_record(*env, *agent, kPlan, kSeed, recorder, nullptr, evaluation_env.get())
        .progress;
  }

  // The run stopped after kSavedAfter episodes, as a signal stops it, and saved.
  void run_until_saved() {
    auto env = make_env("CartPole-v1");
    auto evaluation_env = make_env("CartPole-v1");
    auto agent = agent_for(GetParam(), small_config(GetParam()));
    RunRecorder recorder(out("resumed"), false);
    Checkpointing checkpointing{.between_episodes = [&](const RunState& state) {
      if (state.totals.episodes < kSavedAfter) return true;
      save_training_checkpoint(checkpoint_path(), {{"algo", GetParam()}}, false, state, *agent,
                               *env, evaluation_env.get());
      return false;
    }};
    train_and_record(*env, *agent, kPlan, kSeed, recorder, nullptr, evaluation_env.get(),
                     checkpointing);
  }

  // The rest of the run, in a new process's objects.
  RunState resume() {
    const TrainingCheckpoint checkpoint = read_training_checkpoint(checkpoint_path());
    auto env = make_env("CartPole-v1");
    auto evaluation_env = make_env("CartPole-v1");
    auto agent = agent_for(GetParam(), small_config(GetParam()));
    restore_agent(checkpoint, *agent);
    restore_environments(checkpoint, kSeed, *env, evaluation_env.get());
    RunRecorder recorder = RunRecorder::continuing(
        out("resumed"), checkpoint.progress.totals.episodes, checkpoint.progress.evaluations);
    return train_and_record(*env, *agent, kPlan, kSeed, recorder, nullptr, evaluation_env.get(),
                            {.resume_from = checkpoint.progress})
        .progress;
  }

  std::filesystem::path checkpoint_path() const { return dir_ / "resumed" / kCheckpointFileName; }
};

TEST_P(TrainingCheckpointTest, AResumedRunRecordsWhatTheUninterruptedRunRecords) {
  RunState whole = run_whole();
  run_until_saved();
  RunState resumed = resume();
  ASSERT_EQ(resumed.totals.episodes, kEpisodes);
  EXPECT_EQ(csv("resumed", "episodes.csv"), csv("whole", "episodes.csv"));
  EXPECT_EQ(csv("resumed", "evaluations.csv"), csv("whole", "evaluations.csv"));
  EXPECT_GT(whole.evaluations, 2);  // evaluations before and after the checkpoint
  whole.totals.wall_seconds = resumed.totals.wall_seconds = 0.0;
  EXPECT_EQ(resumed, whole);
}

TEST_P(TrainingCheckpointTest, RefusesAnAgentOfAnotherShapeByName) {
  run_until_saved();
  const TrainingCheckpoint checkpoint = read_training_checkpoint(checkpoint_path());
  Config other = small_config(GetParam());
  other.dim = 128;
  other.hidden_sizes = {16, 8};
  auto agent = agent_for(GetParam(), other);
  EXPECT_THAT(error_of([&] { restore_agent(checkpoint, *agent); }),
              HasSubstr(is_dqn(GetParam()) ? "network tensor online.2 has shape"
                                           : "encoder Theta is 4 x 256 where 4 x 128 is expected"));
}

TEST_P(TrainingCheckpointTest, RefusesAReplayBufferOfAnotherCapacity) {
  run_until_saved();
  const TrainingCheckpoint checkpoint = read_training_checkpoint(checkpoint_path());
  Config other = small_config(GetParam());
  other.replay_capacity = 500;
  auto agent = agent_for(GetParam(), other);
  EXPECT_THAT(error_of([&] { restore_agent(checkpoint, *agent); }),
              HasSubstr(fmt::format("replay capacity is {} where 500 is expected",
                                    small_config(GetParam()).replay_capacity)));
}

std::vector<std::string> algorithms() {
  std::vector<std::string> names{"qhd", "tqhd", "bqhd"};
  if (HDRL_WITH_TORCH) names.insert(names.end(), {"ddqn", "tdqn", "bdqn"});
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, TrainingCheckpointTest, ::testing::ValuesIn(algorithms()),
                         testing::CamelCaseName());

}  // namespace
}  // namespace hdrl

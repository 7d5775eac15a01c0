// A trained agent as a file, through the hdrl command: a run killed at any moment resumes to
// the uninterrupted run's records, a signal stops it at an episode's end with its checkpoint
// written, the saved agent is evaluated and acts, and damaged files are refused by name.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../support/command.hpp"
#include "../support/interrupted_run.hpp"
#include "../support/lines.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/test_names.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"
#include "hdrl/envs/registry.hpp"
#include "hdrl/rng.hpp"
#include "hdrl/run/greedy_policy.hpp"
#include "hdrl/run/training_checkpoint.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::interrupt_after_rows;
using ::testing::Not;
using testing::run_hdrl;

constexpr long long kEpisodes = 60;
const std::vector<std::string> kRun{
    "train",  "--algo", "bqhd",  "--env",  "CartPole-v1", "--episodes", std::to_string(kEpisodes),
    "--seed", "3",      "--set", "dim=128"};

std::string joined(const std::vector<std::string>& words) {
  std::string line;
  for (const auto& word : words) line += (line.empty() ? "" : " ") + word;
  return line;
}

nlohmann::json summary_without_wall_time(const fs::path& directory) {
  std::ifstream in(directory / "summary.json");
  nlohmann::json summary = nlohmann::json::parse(in);
  summary.erase("wall_seconds");
  summary.erase("steps_per_second");
  return summary;
}

class CheckpointCommand : public testing::ScratchDirectoryTest {
 protected:
  std::vector<std::string> run_into(const std::string& name,
                                    std::vector<std::string> extra = {}) const {
    std::vector<std::string> arguments = kRun;
    arguments.insert(arguments.end(), {"--out", out(name)});
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return arguments;
  }
  // A finished run of kRun in DIR/name, its checkpoint the agent's.
  void train_whole(const std::string& name = "whole") const {
    ASSERT_EQ(run_hdrl(joined(run_into(name))).exit_code, 0);
  }
  fs::path checkpoint(const std::string& name = "whole") const {
    return dir_ / name / kCheckpointFileName;
  }
};

TEST_F(CheckpointCommand, ARunKilledAtRandomMomentsResumesToTheUninterruptedRunsRecords) {
  train_whole();
  Pcg64 moments(2026);
  const fs::path directory = dir_ / "killed";
  std::vector<std::string> arguments = run_into("killed", {"--checkpoint-every", "2"});
  int kills = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const long long rows = testing::episode_rows(directory) + moments.integers(1, 12);
    kills += interrupt_after_rows(arguments, directory, rows, SIGKILL, dir_ / "log.txt").signalled;
    arguments = {"train", "--resume", directory.string()};
  }
  EXPECT_GE(kills, 3) << "the run finished before it could be killed";
  const auto finish = run_hdrl(joined(arguments));
  ASSERT_EQ(finish.exit_code, 0) << finish.output;
  EXPECT_EQ(without_wall_time(read(directory / "episodes.csv")),
            without_wall_time(read(dir_ / "whole" / "episodes.csv")));
  EXPECT_EQ(summary_without_wall_time(directory), summary_without_wall_time(dir_ / "whole"));
}

TEST_F(CheckpointCommand, ASignalStopsTheRunAtAnEpisodesEndWithItsCheckpointWritten) {
  train_whole();
  const fs::path directory = dir_ / "stopped";
  const auto stopped =
      interrupt_after_rows(run_into("stopped"), directory, 5, SIGINT, dir_ / "log.txt");
  ASSERT_TRUE(stopped.signalled);
  EXPECT_EQ(stopped.exit_code, 1);
  EXPECT_THAT(read(dir_ / "log.txt"), HasSubstr("SIGINT stopped the run after episode"));
  EXPECT_THAT(read(dir_ / "log.txt"), HasSubstr("hdrl train --resume " + directory.string()));
  EXPECT_FALSE(fs::exists(directory / "summary.json"));
  const auto resumed = run_hdrl("train --resume " + directory.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("resuming bqhd on CartPole-v1 (seed 3) after episode"));
  EXPECT_EQ(without_wall_time(read(directory / "episodes.csv")),
            without_wall_time(read(dir_ / "whole" / "episodes.csv")));
}

TEST_F(CheckpointCommand, SaysAFinishedRunHasNothingToResume) {
  train_whole();
  const auto again = run_hdrl("train --resume " + out("whole"));
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.output, HasSubstr("has finished (60 episodes): there is nothing to resume"));
}

TEST_F(CheckpointCommand, RefusesToReplaceARunKeptOnlyAsACheckpointUnlessAsked) {
  train_whole();
  const auto again = run_hdrl(joined(run_into("whole")) + " --overwrite");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  fs::remove(dir_ / "whole" / "episodes.csv");
  fs::remove(dir_ / "whole" / "summary.json");
  const auto refused = run_hdrl(joined(run_into("whole")));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.output, HasSubstr("already holds a run (checkpoint.hdrl)"));
}

TEST_F(CheckpointCommand, EvaluatesTheSavedAgentGreedily) {
  train_whole();
  const auto evaluated =
      run_hdrl("eval --checkpoint " + out("whole") + " --episodes 4 --seed 9 --out " + out("eval"));
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.output;
  EXPECT_THAT(evaluated.output, HasSubstr("bqhd greedy (majority vote) on CartPole-v1"));
  EXPECT_EQ(testing::episode_rows(dir_ / "eval"), 4);
  const auto one_member = run_hdrl("eval --checkpoint " + out("whole") +
                                   " --member 3 --episodes 2 --out " + out("member"));
  EXPECT_EQ(one_member.exit_code, 0) << one_member.output;
  EXPECT_THAT(one_member.output, HasSubstr("bqhd greedy (sub-model 3)"));
  const auto outside = run_hdrl("eval --checkpoint " + out("whole") +
                                " --member 10 --episodes 2 --out " + out("outside"));
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_THAT(outside.output, HasSubstr("sub-model 10 is outside the ensemble's 0..9"));
}

TEST_F(CheckpointCommand, ActsAsTheLibrarysGreedyPolicyOneLinePerObservation) {
  train_whole();
  const TrainingCheckpoint saved = read_training_checkpoint(checkpoint());
  auto agent = make_agent("bqhd", config_from_json(saved.run["config"]), 4, 2, 3);
  restore_agent(saved, *agent);
  GreedyPolicy policy(std::move(agent), std::nullopt);
  Pcg64 states(7);
  std::string input;
  std::string expected;
  for (int line = 0; line < 50; ++line) {
    std::vector<float> observation;
    for (int i = 0; i < 4; ++i)
      observation.push_back(static_cast<float>(states.uniform(-0.2, 0.2)));
    input += nlohmann::json(observation).dump() + "\n";
    expected += std::to_string(policy.act(observation)) + "\n";
  }
  const auto acted = run_hdrl("act --checkpoint " + out("whole"), write_file("in.jsonl", input));
  ASSERT_EQ(acted.exit_code, 0) << acted.output;
  EXPECT_EQ(acted.output, expected);
}

TEST_F(CheckpointCommand, ActNamesTheFirstBadLineAndKeepsTheActionsBeforeIt) {
  train_whole();
  const auto acted = run_hdrl("act --checkpoint " + out("whole"),
                              write_file("in.jsonl", "[0, 0, 0, 0]\n[0, 0, 0]\n[0, 0, 0, 0]\n"));
  EXPECT_EQ(acted.exit_code, 1);
  const std::vector<std::string> lines = testing::lines_of(acted.output);
  ASSERT_EQ(lines.size(), 2U) << acted.output;
  EXPECT_THAT(lines[0], ::testing::MatchesRegex("[01]"));
  EXPECT_THAT(lines[1], HasSubstr("line 2: the observation has 3 values, the agent takes 4"));
}

TEST_F(CheckpointCommand, FineTunesFromAnotherRunsAgentOfTheSameAlgorithmAndShape) {
  train_whole();
  auto fine_tune = [&](const std::string& settings, const std::string& name) {
    return run_hdrl("train " + settings + " --env CartPole-v1 --episodes 3 --init-from " +
                    out("whole") + " --out " + out(name));
  };
  const auto tuned = fine_tune("--algo bqhd --set dim=128", "tuned");
  ASSERT_EQ(tuned.exit_code, 0) << tuned.output;
  EXPECT_THAT(tuned.output, HasSubstr("starting from the agent of " + out("whole")));
  const auto other_algorithm = fine_tune("--algo qhd", "qhd");
  EXPECT_EQ(other_algorithm.exit_code, 1);
  EXPECT_THAT(other_algorithm.output, HasSubstr("its agent is bqhd, this run's is qhd"));
  const auto other_shape = fine_tune("--algo bqhd --set dim=64", "small");
  EXPECT_EQ(other_shape.exit_code, 1);
  EXPECT_THAT(other_shape.output, HasSubstr("encoder Theta is 4 x 128 where 4 x 64 is expected"));
}

// A damaged checkpoint, and what the command says of it.
struct Damage {
  const char* name;
  void (*damage)(std::string& bytes);
  const char* message;
};

void PrintTo(const Damage& damage, std::ostream* out) { *out << damage.name; }

class DamagedCheckpoint : public CheckpointCommand, public ::testing::WithParamInterface<Damage> {};

TEST_P(DamagedCheckpoint, IsRefusedWithOneClearMessage) {
  train_whole();
  std::string bytes = read(checkpoint());
  GetParam().damage(bytes);
  std::ofstream(checkpoint(), std::ios::binary | std::ios::trunc) << bytes;
  for (const std::string& command :
       {"eval --checkpoint " + out("whole") + " --episodes 2 --out " + out("eval"),
        "act --checkpoint " + out("whole"), "train --resume " + out("whole")}) {
    const auto result = run_hdrl(command);
    EXPECT_EQ(result.exit_code, 1) << command;
    EXPECT_THAT(result.output, HasSubstr(GetParam().message)) << command;
    EXPECT_THAT(result.output, Not(HasSubstr("internal error"))) << command;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Damages, DamagedCheckpoint,
    ::testing::Values(Damage{"Truncated",
                             [](std::string& bytes) { bytes.resize(bytes.size() / 2); },
                             "is cut short"},
                      Damage{"BitFlipped",
                             [](std::string& bytes) {
                               bytes[bytes.size() / 2] =
                                   static_cast<char>(bytes[bytes.size() / 2] ^ 4);
                             },
                             "is corrupt (its checksum does not match its contents)"},
                      Damage{"WrongVersion", [](std::string& bytes) { bytes[8] = 7; },
                             "has format version 7; this build reads versions 1 to 3"},
                      Damage{"NotACheckpoint", [](std::string& bytes) { bytes = "{\"run\": 1}"; },
                             "is not an hdrl checkpoint"}),
    testing::NameMember());

}  // namespace
}  // namespace hdrl

// train_and_record, what `hdrl train` runs, driven here without the binary: a scripted
// environment and agent, and the run's files in a scratch directory.

#include "hdrl/run/recorded_training.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../support/lines.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/scripted_run.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using testing::lines_of;
using testing::ScriptedAgent;
using testing::ScriptedEnv;
using ::testing::ThrowsMessage;

class TrainAndRecord : public testing::ScratchDirectoryTest {
 protected:
  TrainingOutcome train(const TrainingPlan& plan, std::vector<int> action_by_episode = {},
                        Env* env = nullptr) {
    ScriptedAgent agent(std::move(action_by_episode));
    RunRecorder recorder(out(), true);
    return train_and_record(env ? *env : env_, agent, plan, 7, recorder,
                            [&](const EpisodeRecord& episode, double mean_return_last20) {
                              progress_.push_back({episode.episode, mean_return_last20});
                            });
  }
  // episodes.csv's rows below its header, without wall_seconds.
  std::vector<std::string> rows() const {
    std::vector<std::string> lines =
        lines_of(without_wall_time(read(dir_ / "run" / "episodes.csv")));
    lines.erase(lines.begin());
    return lines;
  }

  struct Progress {
    long long episode;
    double mean_return_last20;
  };
  RunRecorder& recorder() { return recorder_.emplace(out(), true); }

  ScriptedEnv env_{2};  // with ScriptedAgent: an episode returns 2 * (1 + its action)
  ScriptedAgent agent_;
  std::optional<RunRecorder> recorder_;
  std::vector<Progress> progress_;
};

TEST_F(TrainAndRecord, RecordsAGreedyEvaluationEveryPeriodOnItsOwnEnvironment) {
  ScriptedEnv evaluation_env(3);
  ScriptedAgent agent({1, 1, 1, 1, 1});
  RunRecorder recorder(out(), true);
  const TrainingOutcome outcome = train_and_record(
      env_, agent, {.steps = 10, .evaluation = EvaluationPlan{.every_steps = 4, .episodes = 2}}, 7,
      recorder, nullptr, &evaluation_env);
  // Evaluations after steps 4 and 8, two greedy episodes each of 3 steps at 1 a step.
  EXPECT_EQ(lines_of(read(dir_ / "run" / "evaluations.csv")),
            (std::vector<std::string>{kEvaluationsHeader, "4,2,3,3,3", "8,4,3,3,3"}));
  EXPECT_EQ(agent.greedy_acts, 12);
  EXPECT_EQ(evaluation_env.seeds.front(), std::optional(evaluation_seed(7)));
  EXPECT_EQ(env_.seeds.front(), std::optional<std::uint64_t>(7));
  ASSERT_TRUE(outcome.progress.best_evaluation.has_value());
  EXPECT_EQ(outcome.progress.best_evaluation->total_steps, 4);  // the first of equal means
  EXPECT_EQ(outcome.progress.last_evaluation->total_steps, 8);
}

TEST_F(TrainAndRecord, RefusesAnEvaluationPlanThatIsNotPositiveOrHasNoEnvironment) {
  ScriptedEnv evaluation_env(3);
  EXPECT_THAT(
      [&] {
        train_and_record(env_, agent_,
                         {.steps = 10, .evaluation = EvaluationPlan{.every_steps = 0}}, 7,
                         recorder(), nullptr, &evaluation_env);
      },
      ThrowsMessage<Error>(HasSubstr("a positive period")));
  EXPECT_THAT(
      [&] {
        train_and_record(env_, agent_,
                         {.steps = 10, .evaluation = EvaluationPlan{.every_steps = 5}}, 7,
                         recorder(), nullptr, nullptr);
      },
      ThrowsMessage<Error>(HasSubstr("an environment of its own")));
}

TEST_F(TrainAndRecord, WritesOneRowPerFinishedEpisodeWithTheStepsSoFar) {
  const TrainingOutcome outcome = train({.steps = 7}, {0, 1, 0, 1});
  // episode,return,length,total_steps; the fourth episode is cut at step 7 and not written.
  EXPECT_EQ(rows(), (std::vector<std::string>{"1,2,2,2", "2,4,2,4", "3,2,2,6"}));
  EXPECT_EQ(outcome.progress.totals.episodes, 3);
  EXPECT_EQ(outcome.progress.totals.total_steps, 7);
}

TEST_F(TrainAndRecord, WritesTodaysColumnsForAnEnvironmentWithoutAFurthestState) {
  train({.episodes = 2});
  EXPECT_EQ(lines_of(read(dir_ / "run" / "episodes.csv")).front(),
            "episode,return,length,total_steps,wall_seconds");
}

TEST_F(TrainAndRecord, EndsEachRowWithTheFurthestStateOfTheEpisodesLastStep) {
  ScriptedEnv env(2, /*reports_furthest_state=*/true);
  train({.steps = 7}, {0, 1, 0, 1}, &env);
  EXPECT_EQ(lines_of(read(dir_ / "run" / "episodes.csv")).front(),
            "episode,return,length,total_steps,wall_seconds,furthest_state");
  // Step 2 of episode e reports 10 e + 2; the fourth episode is cut at step 7 and not written.
  EXPECT_EQ(rows(), (std::vector<std::string>{"1,2,2,2,12", "2,4,2,4,22", "3,2,2,6,32"}));
}

TEST_F(TrainAndRecord, RefusesAnEpisodeWithoutTheFurthestStateThatTheFirstReported) {
  RunRecorder recorder(out(), true);
  recorder.record({.episode = 1, .furthest_state = 3});
  EXPECT_THAT([&] { recorder.record({.episode = 2}); },
              ThrowsMessage<Error>(
                  HasSubstr("episode 2 does not report furthest_state, unlike the first episode")));
}

TEST_F(TrainAndRecord, SolveRuleStopsAtTheEpisodeThatMakesCountAtOrAboveTheReturn) {
  // Returns 4, 2, 4, 2, 4, 4, ...: the third return of at least 4 is episode 5's.
  const TrainingOutcome outcome =
      train({.episodes = 50, .solve = SolveRule{.min_return = 4.0, .count = 3}}, {1, 0, 1, 0, 1});
  EXPECT_EQ(outcome.solved_episode, std::optional<long long>(5));
  EXPECT_EQ(outcome.progress.totals.episodes, 5);
  EXPECT_EQ(rows().size(), 5U);
}

TEST_F(TrainAndRecord, SolveRuleUnmetRunsTheWholeBudget) {
  const TrainingOutcome outcome =
      train({.episodes = 6, .solve = SolveRule{.min_return = 4.5, .count = 1}});
  EXPECT_EQ(outcome.solved_episode, std::nullopt);
  EXPECT_EQ(outcome.progress.totals.episodes, 6);
}

TEST_F(TrainAndRecord, KeepsTheMeanReturnOfTheLastTwentyEpisodes) {
  std::vector<int> actions(25);
  for (std::size_t e = 0; e < actions.size(); ++e) actions[e] = e % 3 == 0 ? 1 : 0;
  const TrainingOutcome outcome = train({.episodes = 25}, actions);
  std::vector<double> returns;
  for (const int action : actions) returns.push_back(2.0 * (1 + action));
  const double last20 = std::accumulate(returns.begin() + 5, returns.end(), 0.0) / 20.0;
  ASSERT_TRUE(outcome.mean_return_last20.has_value());
  EXPECT_DOUBLE_EQ(*outcome.mean_return_last20, last20);
  ASSERT_EQ(progress_.size(), 25U);
  EXPECT_EQ(progress_.front().mean_return_last20, returns.front());
  EXPECT_EQ(progress_.back().episode, 25);
  EXPECT_EQ(progress_.back().mean_return_last20, *outcome.mean_return_last20);
}

TEST_F(TrainAndRecord, HasNoMeanReturnWhenNoEpisodeFinished) {
  const TrainingOutcome outcome = train({.steps = 1});
  EXPECT_EQ(outcome.mean_return_last20, std::nullopt);
  EXPECT_TRUE(rows().empty());
  EXPECT_TRUE(progress_.empty());
}

TEST_F(TrainAndRecord, RejectsASolveRuleThatCannotBeMet) {
  for (const SolveRule rule :
       {SolveRule{.min_return = 1.0, .count = 0}, SolveRule{.min_return = std::nan(""), .count = 3},
        SolveRule{.min_return = std::numeric_limits<double>::infinity(), .count = 3}}) {
    EXPECT_THAT([&] { train({.episodes = 2, .solve = rule}); },
                ThrowsMessage<Error>(HasSubstr("a solve rule needs a finite return and a positive "
                                               "episode count")));
  }
}

TEST(AddOutcome, RecordsTheMeanAndTheSolveRuleWithItsEpisode) {
  nlohmann::json summary;
  add_outcome(summary, {.episodes = 9, .solve = SolveRule{.min_return = 2.5, .count = 4}},
              {.mean_return_last20 = 3.25, .solved_episode = 8});
  EXPECT_EQ(summary["mean_return_last20"], 3.25);
  EXPECT_EQ(summary["solve_rule"]["return"], 2.5);
  EXPECT_EQ(summary["solve_rule"]["count"], 4);
  EXPECT_EQ(summary["solved_episode"], 8);
}

TEST(AddOutcome, RecordsWhatIsMissingAsNull) {
  nlohmann::json summary;
  add_outcome(summary, {.episodes = 9, .solve = SolveRule{.min_return = 2.5, .count = 4}}, {});
  EXPECT_TRUE(summary["mean_return_last20"].is_null());
  EXPECT_TRUE(summary["solved_episode"].is_null());
}

TEST(AddOutcome, LeavesOutTheSolveRuleOfARunWithoutOne) {
  nlohmann::json summary;
  add_outcome(summary, {.episodes = 9}, {.mean_return_last20 = 1.0});
  EXPECT_FALSE(summary.contains("solve_rule"));
  EXPECT_FALSE(summary.contains("solved_episode"));
}

}  // namespace
}  // namespace hdrl

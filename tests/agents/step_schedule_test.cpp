#include "hdrl/agents/step_schedule.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

namespace hdrl {
namespace {

CommonConfig schedule_config() {
  CommonConfig config;
  config.ensemble_size = 10;
  config.batch_size = 4;
  config.train_every = 3;
  config.target_sync = 5;
  return config;
}

// The steps (1-based) at which count_step said `what` was due over `steps` steps, the buffer
// holding one transition more at each.
template <class Due>
std::vector<long long> due_steps(StepSchedule& schedule, int steps, Due what) {
  std::vector<long long> due;
  for (int replay_size = 1; replay_size <= steps; ++replay_size) {
    if (what(schedule.count_step(replay_size))) due.push_back(schedule.state().steps);
  }
  return due;
}

TEST(StepSchedule, TrainsEveryTrainEveryStepsOnceTheBufferHoldsAMinibatch) {
  StepSchedule schedule(schedule_config());
  EXPECT_EQ(due_steps(schedule, 12, [](StepDue due) { return due.train; }),
            (std::vector<long long>{6, 9, 12}));
}

TEST(StepSchedule, WaitsForLearningStartsStepsBeforeTheFirstUpdate) {
  CommonConfig config = schedule_config();
  config.learning_starts = 7;
  StepSchedule schedule(config);
  EXPECT_EQ(due_steps(schedule, 15, [](StepDue due) { return due.train; }),
            (std::vector<long long>{9, 12, 15}));
}

TEST(StepSchedule, WaitsForLearningStartsEpisodesToEndWhenCountingEpisodes) {
  CommonConfig config = schedule_config();
  config.learning_starts = 2;
  config.learning_starts_unit = CountUnit::episodes;
  StepSchedule schedule(config);
  std::vector<long long> due;
  for (int step = 1; step <= 15; ++step) {
    if (schedule.count_step(step).train) due.push_back(step);
    if (step == 5 || step == 10) schedule.count_episode();  // episodes of 5 steps
  }
  EXPECT_EQ(due, (std::vector<long long>{12, 15}));
}

TEST(FirstUpdateStep, IsTheFirstStepCountStepTrainsOn) {
  struct Case {
    int batch_size, learning_starts, train_every;
    CountUnit unit;
  };
  for (const Case& c : {Case{32, 0, 1, CountUnit::steps}, Case{4, 7, 3, CountUnit::steps},
                        Case{64, 1000, 4, CountUnit::steps}, Case{64, 1000, 256, CountUnit::steps},
                        Case{8, 20, 1, CountUnit::steps}, Case{4, 0, 3, CountUnit::episodes}}) {
    SCOPED_TRACE(::testing::Message() << "B " << c.batch_size << ", learning_starts "
                                      << c.learning_starts << ", train_every " << c.train_every);
    CommonConfig config = schedule_config();
    config.batch_size = c.batch_size;
    config.learning_starts = c.learning_starts;
    config.learning_starts_unit = c.unit;
    config.train_every = c.train_every;
    StepSchedule schedule(config);
    const std::vector<long long> trained =
        due_steps(schedule, 2000, [](StepDue due) { return due.train; });
    ASSERT_FALSE(trained.empty());
    EXPECT_EQ(first_update_step(config), trained.front());
  }
}

TEST(FirstUpdateStep, IsNoneWhenTheWarmUpCountsEpisodes) {
  CommonConfig config = schedule_config();
  config.learning_starts = 3;
  config.learning_starts_unit = CountUnit::episodes;
  EXPECT_EQ(first_update_step(config), std::nullopt);
}

TEST(StepSchedule, ShrinksTheStepLinearlyOverLearningRateDecaySteps) {
  CommonConfig config = schedule_config();
  config.learning_rate = 0.1;
  config.learning_rate_decay = 8;
  config.learning_rate_final_ratio = 0.25;
  StepSchedule schedule(config);
  std::vector<double> steps{schedule.learning_rate()};
  for (int replay_size = 1; replay_size <= 10; ++replay_size) {
    schedule.count_step(replay_size);
    steps.push_back(schedule.learning_rate());
  }
  const std::vector<double> expected{0.1,     0.090625, 0.08125, 0.071875, 0.0625, 0.053125,
                                     0.04375, 0.034375, 0.025,   0.025,    0.025};
  ASSERT_EQ(steps.size(), expected.size());
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_NEAR(steps[i], expected[i], 1e-15) << i;
}

TEST(StepSchedule, KeepsTheStepExactlyAtLearningRateWhenTheFinalRatioIsOne) {
  CommonConfig config = schedule_config();
  config.learning_rate = 0.07;
  config.learning_rate_decay = 5;
  StepSchedule schedule(config);
  for (int replay_size = 1; replay_size <= 8; ++replay_size) {
    schedule.count_step(replay_size);
    EXPECT_EQ(schedule.learning_rate(), 0.07) << replay_size;
  }
}

TEST(StepSchedule, CopiesTheTargetEveryTargetSyncSteps) {
  StepSchedule schedule(schedule_config());
  EXPECT_EQ(due_steps(schedule, 12, [](StepDue due) { return due.sync_target; }),
            (std::vector<long long>{5, 10}));
  for (int episode = 0; episode < 10; ++episode) EXPECT_FALSE(schedule.count_episode());
}

TEST(StepSchedule, CopiesTheTargetEveryTargetSyncEpisodesWhenCountingEpisodes) {
  CommonConfig config = schedule_config();
  config.target_sync_unit = CountUnit::episodes;
  StepSchedule schedule(config);
  EXPECT_TRUE(due_steps(schedule, 12, [](StepDue due) { return due.sync_target; }).empty());
  std::vector<long long> due;
  for (int episode = 0; episode < 10; ++episode) {
    if (schedule.count_episode()) due.push_back(schedule.state().episodes);
  }
  EXPECT_EQ(due, (std::vector<long long>{5, 10}));
}

TEST(StepSchedule, CountsUpdatesOnlyWhenTold) {
  StepSchedule schedule(schedule_config());
  due_steps(schedule, 12, [](StepDue due) { return due.train; });
  EXPECT_EQ(schedule.state().updates, 0);
  schedule.count_update();
  EXPECT_EQ(schedule.state(), (ScheduleState{.steps = 12, .episodes = 0, .updates = 1}));
}

// Whether start_episode (or start_step) drew from the generator: the next draw then differs.
bool draws_at(Resample resample, bool at_episode_start) {
  CommonConfig config = schedule_config();
  config.resample = resample;
  StepSchedule schedule(config);
  Pcg64 used(7);
  Pcg64 untouched(7);
  if (at_episode_start) {
    schedule.start_episode(used);
  } else {
    schedule.start_step(used);
  }
  return used.next_u64() != untouched.next_u64();
}

TEST(StepSchedule, RedrawsTheActingMemberOnlyAtItsResampleUnit) {
  EXPECT_TRUE(draws_at(Resample::episode, /*at_episode_start=*/true));
  EXPECT_FALSE(draws_at(Resample::episode, /*at_episode_start=*/false));
  EXPECT_TRUE(draws_at(Resample::step, /*at_episode_start=*/false));
  EXPECT_FALSE(draws_at(Resample::step, /*at_episode_start=*/true));
}

TEST(StepSchedule, DrawsTheActingMemberFromTheWholeEnsemble) {
  CommonConfig config = schedule_config();
  config.resample = Resample::step;
  StepSchedule schedule(config);
  Pcg64 rng(3);
  std::vector<int> seen(config.ensemble_size, 0);
  for (int step = 0; step < 500; ++step) {
    schedule.start_step(rng);
    ++seen.at(schedule.state().acting_member);
  }
  for (const int count : seen) EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace hdrl

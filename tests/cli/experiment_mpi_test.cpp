// hdrl experiment run by the two processes of an MPI job gives the aggregate of one process, seed
// for seed, and a rerun resumes from what the job finished.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "../support/command.hpp"
#include "../support/scratch_directory.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;
using testing::run_command;
using testing::run_hdrl;

// A quick experiment small enough for every test run.
const std::string kExperiment = "experiment chain --quick --algos qhd,bqhd --no-plot --out ";

class ExperimentOnMpi : public testing::ScratchDirectoryTest {
 protected:
  // Two processes on this machine's cores, whatever their number, as the root user CI runs as.
  testing::CommandResult run_job(const std::string& arguments) const {
    return run_command(std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
                       HDRL_MPIEXEC + " -np 2 --oversubscribe '" + HDRL_COMMAND + "' " + arguments);
  }
  nlohmann::json aggregate(const std::string& name) const {
    return nlohmann::json::parse(read(dir_ / name / "aggregate.json"));
  }
  // Each group's per-seed results, without the times, which no two runs share.
  static nlohmann::json results_without_times(nlohmann::json aggregate) {
    for (auto& group : aggregate["groups"]) {
      for (const char* time : {"wall_seconds", "us_per_step", "seconds_per_episode"}) {
        group["metrics"].erase(time);
      }
    }
    return aggregate["groups"];
  }
};

TEST_F(ExperimentOnMpi, SharedByTwoProcessesAggregatesAsOneProcessSeedForSeed) {
  const auto alone = run_hdrl(kExperiment + out("alone"));
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  const auto job = run_job(kExperiment + out("job"));
  ASSERT_EQ(job.exit_code, 0) << job.output;
  EXPECT_THAT(job.output, HasSubstr("shared by the 2 processes of an MPI job"));
  EXPECT_THAT(job.output, HasSubstr("[rank 1]"));  // the second process ran trials too

  const nlohmann::json shared = results_without_times(aggregate("job"));
  EXPECT_EQ(shared.size(), 4U);
  EXPECT_EQ(shared, results_without_times(aggregate("alone")));
}

TEST_F(ExperimentOnMpi, ResumesWhatAnEarlierJobFinished) {
  ASSERT_EQ(run_job(kExperiment + out("job")).exit_code, 0);
  const auto again = run_job(kExperiment + out("job"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("8 trials (8 finished before)"));
  EXPECT_THAT(again.output, ::testing::Not(HasSubstr("[rank")));
}

TEST_F(ExperimentOnMpi, RefusesJobsBecauseEachProcessRunsOneTrialAtATime) {
  const auto job = run_job(kExperiment + out("job") + " --jobs 2");
  EXPECT_NE(job.exit_code, 0);
  EXPECT_THAT(job.output, HasSubstr("start as many processes as trials should run at once"));
}

}  // namespace
}  // namespace hdrl

// hdrl experiment at its --quick size: every experiment's outputs have the shape and contents
// the plots and docs rely on; reruns resume; a directory of other settings is refused.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "../support/command.hpp"
#include "../support/lines.hpp"
#include "../support/scratch_directory.hpp"
#include "../support/test_names.hpp"
#include "hdrl/agents/algorithms.hpp"
#include "hdrl/config.hpp"
#include "hdrl/error.hpp"
#include "hdrl/experiment/experiment_spec.hpp"
#include "hdrl/hdc/kernels.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::lines_of;
using testing::run_hdrl;

const fs::path kExperiments = fs::path(HDRL_SOURCE_DIR) / "experiments";

class ExperimentDirectory : public testing::ScratchDirectoryTest {
 protected:
  // The command makes its --out directory itself: hand it one that does not exist yet.
  void SetUp() override {
    ScratchDirectoryTest::SetUp();
    out_ = dir_ / "experiment";
  }

  testing::CommandResult experiment(const std::string& arguments) {
    return run_hdrl("experiment " + arguments + " --out '" + out_.string() + "'");
  }

  fs::path out_;
};

// Whether this CPU and kernel path (HDRL_KERNELS, which hdrl inherits) have bfloat16 products.
bool runs_bf16_products() {
  try {
    bf16_product_transposed(kernels());
    return true;
  } catch (const Error&) {
    return false;
  }
}

class QuickExperiment : public ExperimentDirectory,
                        public ::testing::WithParamInterface<std::string> {};

TEST_P(QuickExperiment, WritesEveryTrialTheAggregateAndThePlots) {
  const ExperimentSpec spec = load_experiment(kExperiments, GetParam(), true);
  const auto& dqns = dqn_algorithms();
  const bool runs_dqn = std::any_of(spec.algos.begin(), spec.algos.end(), [&](const auto& algo) {
    return std::find(dqns.begin(), dqns.end(), algo) != dqns.end();
  });
  const auto result = experiment(GetParam() + " --quick --jobs 2");
  const bool sets_bf16 = std::any_of(spec.variants.begin(), spec.variants.end(), [](const auto& v) {
    return std::find(v.sets.begin(), v.sets.end(), "bf16_products=true") != v.sets.end();
  });
  if (sets_bf16 && !runs_bf16_products()) {
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_THAT(result.output, HasSubstr("bf16_products = true needs"));
    return;
  }
  if (runs_dqn && !HDRL_HAS_DQN) {
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_THAT(result.output, HasSubstr("this build of hdrl has no DQN agents"));
    EXPECT_FALSE(fs::exists(out_ / "trials")) << "refused before the first trial";
    return;
  }
  ASSERT_EQ(result.exit_code, 0) << result.output;

  // Chain and DeepSea report how far each episode got; the other environments do not.
  auto reports_furthest_state = [](const std::string& env) {
    return env.starts_with("Chain-") || env.starts_with("DeepSea-");
  };
  std::set<std::tuple<std::string, std::string, std::string>> groups;
  for (const Trial& trial : spec.trials()) {
    const fs::path directory = out_ / trial.directory();
    const auto episodes = lines_of(read(directory / "episodes.csv"));
    ASSERT_GE(episodes.size(), 2U) << directory;
    EXPECT_EQ(episodes.front(), std::string("episode,return,length,total_steps,wall_seconds") +
                                    (reports_furthest_state(trial.env) ? ",furthest_state" : ""));
    const auto summary = nlohmann::json::parse(read(directory / "summary.json"));
    EXPECT_EQ(summary["algo"], trial.algo);
    EXPECT_EQ(summary["env"], trial.env);
    EXPECT_EQ(summary["seed"], trial.seed);
    EXPECT_EQ(summary["episodes"], episodes.size() - 1);
    groups.insert({trial.variant, trial.algo, trial.env});
  }
  // Progress: one line per trial when the output is not a terminal, nothing more.
  EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '['),
            static_cast<long>(spec.trials().size()))
      << result.output;

  const auto aggregate = nlohmann::json::parse(read(out_ / "aggregate.json"));
  EXPECT_EQ(aggregate["experiment"], GetParam());
  EXPECT_TRUE(aggregate["quick"].get<bool>());
  ASSERT_EQ(aggregate["groups"].size(), groups.size());
  std::size_t metric_rows = 0;
  for (const auto& group : aggregate["groups"]) {
    EXPECT_TRUE(groups.contains({group["variant"], group["algo"], group["env"]}));
    EXPECT_EQ(group["trials"], spec.seeds);
    const auto& metrics = group["metrics"];
    for (const char* name : {"final_return", "wall_seconds", "us_per_step", "episodes"}) {
      ASSERT_TRUE(metrics.contains(name)) << name;
      EXPECT_EQ(metrics[name]["n"], spec.seeds) << name;
      EXPECT_EQ(metrics[name]["values"].size(), spec.seeds) << name;
    }
    EXPECT_GT(metrics["us_per_step"]["median"].get<double>(), 0.0);
    EXPECT_EQ(metrics.contains("furthest_state"), reports_furthest_state(group["env"]));
    if (spec.solve) {  // the chain: whether each run solved it
      for (const auto& solved : metrics["solved"]["values"]) {
        EXPECT_TRUE(solved == 0.0 || solved == 1.0);
      }
    }
    if (!spec.variable.empty()) {
      EXPECT_TRUE(group["value"].is_number());
    }
    if (!spec.baseline.empty()) {  // speed-ups against the same seed's baseline run
      EXPECT_EQ(metrics["speedup"]["n"], spec.seeds);
      if (group["variant"] == spec.baseline) {
        EXPECT_EQ(metrics["speedup"]["mean"], 1.0);
      }
    }
    metric_rows += metrics.size();
  }
  const auto csv = lines_of(read(out_ / "aggregate.csv"));
  EXPECT_EQ(csv.front(), "variant,value,algo,env,metric,n,mean,sd,ci95_low,ci95_high,median");
  EXPECT_EQ(csv.size(), 1 + metric_rows);
  EXPECT_EQ(lines_of(read(out_ / "curves.csv")).front(),
            "variant,algo,env,episode,n,mean,sd,ci95_low,ci95_high,wall_seconds_mean");
  for (const auto& plot : spec.plots) {
    EXPECT_EQ(read(out_ / (plot + ".png")).substr(1, 3), "PNG") << plot;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryExperiment, QuickExperiment,
                         ::testing::ValuesIn(experiment_names(kExperiments)),
                         testing::CamelCaseName());

TEST_F(ExperimentDirectory, RerunSkipsFinishedTrialsAndRedoesAnUnfinishedOneIdentically) {
  ASSERT_EQ(experiment("fig8a --quick --no-plot").exit_code, 0);
  const fs::path trial = out_ / "trials/p=0.5/bqhd/CartPole-long/seed-1";
  const auto before = without_wall_time(read(trial / "episodes.csv"));

  const auto again = experiment("fig8a --quick --no-plot");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("8 trials (8 finished before)"));
  EXPECT_THAT(again.output, ::testing::Not(HasSubstr("[1/")));

  fs::remove(trial / "summary.json");  // as if killed before it finished
  const auto resumed = experiment("fig8a --quick --no-plot");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("8 trials (7 finished before)"));
  EXPECT_THAT(resumed.output, HasSubstr("[8/8] p=0.5 bqhd CartPole-long seed 1 done"));
  EXPECT_EQ(without_wall_time(read(trial / "episodes.csv")), before);
}

TEST_F(ExperimentDirectory, MoreSeedsLaterAddsTrialsAndKeepsTheFinishedOnes) {
  ASSERT_EQ(experiment("fig8a --quick --seeds 1 --no-plot").exit_code, 0);
  const auto more = experiment("fig8a --quick --seeds 2 --no-plot");
  ASSERT_EQ(more.exit_code, 0) << more.output;
  EXPECT_THAT(more.output, HasSubstr("8 trials (4 finished before)"));
}

TEST_F(ExperimentDirectory, RefusesADirectoryHoldingTheSameTrialsRunWithOtherSettings) {
  ASSERT_EQ(experiment("fig8a --quick --seeds 1 --no-plot").exit_code, 0);
  const fs::path summary = out_ / "trials/p=1/bqhd/CartPole-long/seed-0/summary.json";
  const std::string kept = read(summary);
  const auto full = experiment("fig8a --seeds 1 --no-plot");
  EXPECT_EQ(full.exit_code, 1);
  EXPECT_THAT(full.output, HasSubstr("holds a finished trial run with other settings"));
  EXPECT_EQ(read(summary), kept);
}

TEST_F(ExperimentDirectory, RejectsNonPositiveSeedsAndJobs) {
  const auto seeds = experiment("fig8a --quick --seeds 0");
  EXPECT_EQ(seeds.exit_code, 1);
  EXPECT_THAT(seeds.output, HasSubstr("--seeds must be positive"));
  const auto jobs = experiment("fig8a --quick --jobs 0");
  EXPECT_EQ(jobs.exit_code, 1);
  EXPECT_THAT(jobs.output, HasSubstr("--jobs must be positive"));
  EXPECT_FALSE(fs::exists(out_ / "trials"));
}

TEST_F(ExperimentDirectory, RunsPartOfAnExperimentAndTheRestLater) {
  const auto part = experiment("chain --quick --algos qhd,bqhd --envs Chain-20 --no-plot");
  ASSERT_EQ(part.exit_code, 0) << part.output;
  EXPECT_THAT(part.output, HasSubstr("4 trials (0 finished before)"));
  const nlohmann::json aggregate = nlohmann::json::parse(read(out_ / "aggregate.json"));
  EXPECT_EQ(aggregate["algos"], (nlohmann::json{"qhd", "bqhd"}));
  EXPECT_EQ(aggregate["envs"], (nlohmann::json{"Chain-20"}));
  EXPECT_EQ(aggregate["groups"].size(), 2U);
  EXPECT_EQ(aggregate["left_out"], nlohmann::json::array());
  EXPECT_FALSE(fs::exists(out_ / "trials/default/tqhd"));

  const auto more = experiment("chain --quick --algos qhd,bqhd --no-plot");
  ASSERT_EQ(more.exit_code, 0) << more.output;
  EXPECT_THAT(more.output, HasSubstr("8 trials (4 finished before)"));
}

TEST_F(ExperimentDirectory, FinishedOnlyAggregatesTheFinishedConfigurationsAndRunsNothing) {
  ASSERT_EQ(experiment("chain --quick --algos qhd --no-plot").exit_code, 0);
  // One of bqhd's two seeds on Chain-10: that configuration is unfinished, not half-aggregated.
  ASSERT_EQ(experiment("chain --quick --algos bqhd --envs Chain-10 --seeds 1 --no-plot").exit_code,
            0);

  const auto partial = experiment("chain --quick --algos qhd,bqhd --finished-only --no-plot");
  ASSERT_EQ(partial.exit_code, 0) << partial.output;
  EXPECT_THAT(partial.output,
              HasSubstr("the 2 of 4 configurations whose trials have all finished"));
  EXPECT_THAT(partial.output, ::testing::Not(HasSubstr("[1/")));
  EXPECT_FALSE(fs::exists(out_ / "trials/default/bqhd/Chain-10/seed-1/summary.json"));
  EXPECT_FALSE(fs::exists(out_ / "trials/default/bqhd/Chain-20"));

  const nlohmann::json aggregate = nlohmann::json::parse(read(out_ / "aggregate.json"));
  ASSERT_EQ(aggregate["groups"].size(), 2U);
  for (const auto& group : aggregate["groups"]) EXPECT_EQ(group["algo"], "qhd");
  EXPECT_EQ(aggregate["left_out"], nlohmann::json::parse(R"([
      {"variant": "default", "algo": "bqhd", "env": "Chain-10"},
      {"variant": "default", "algo": "bqhd", "env": "Chain-20"}])"));
}

TEST_F(ExperimentDirectory, FinishedOnlyRefusesADirectoryWithNoFinishedConfiguration) {
  const auto result = experiment("fig8a --quick --finished-only --no-plot");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              HasSubstr("no configuration of experiment 'fig8a' has finished all its trials"));
  EXPECT_FALSE(fs::exists(out_ / "aggregate.json"));
}

// An aggregate without the times, which differ from run to run.
nlohmann::json without_times(nlohmann::json aggregate) {
  for (auto& group : aggregate["groups"]) {
    for (const char* time : {"wall_seconds", "us_per_step", "seconds_per_episode"}) {
      EXPECT_EQ(group["metrics"].erase(time), 1U) << time;
    }
  }
  return aggregate;
}

class MergedSittings : public ExperimentDirectory {
 protected:
  // An earlier sitting that ran QHD on the quick chain, of which only the aggregate is kept.
  void SetUp() override {
    ExperimentDirectory::SetUp();
    earlier_ = dir_ / "earlier";
    const auto sitting = run_hdrl("experiment chain --quick --algos qhd --no-plot --out '" +
                                  earlier_.string() + "'");
    ASSERT_EQ(sitting.exit_code, 0) << sitting.output;
    fs::remove_all(earlier_ / "trials");
  }

  std::string merge_earlier() const {
    return " --merge '" + (earlier_ / "aggregate.json").string() + "'";
  }

  fs::path earlier_;
};

TEST_F(MergedSittings, GiveTheAggregateOfOneRunOfAllTheirConfigurations) {
  ASSERT_EQ(experiment("chain --quick --algos bqhd --no-plot").exit_code, 0);
  const auto merged =
      experiment("chain --quick --algos qhd,bqhd --finished-only --no-plot" + merge_earlier());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr("merged 2 configurations' results from"));

  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(
      run_hdrl("experiment chain --quick --algos qhd,bqhd --no-plot --out '" + whole.string() + "'")
          .exit_code,
      0);
  const auto merged_aggregate = nlohmann::json::parse(read(out_ / "aggregate.json"));
  EXPECT_EQ(merged_aggregate["left_out"], nlohmann::json::array());
  EXPECT_EQ(without_times(merged_aggregate)["groups"],
            without_times(nlohmann::json::parse(read(whole / "aggregate.json")))["groups"]);
  EXPECT_EQ(lines_of(read(out_ / "aggregate.csv")).size(),
            lines_of(read(whole / "aggregate.csv")).size());
}

TEST_F(MergedSittings, RefuseResultsThatDifferFromThisRunsAndKeepTheAggregateWritten) {
  nlohmann::json tampered = nlohmann::json::parse(read(earlier_ / "aggregate.json"));
  tampered["groups"][0]["metrics"]["total_steps"]["values"][1] = 1.0;
  std::ofstream(earlier_ / "aggregate.json") << tampered.dump(2);
  ASSERT_EQ(experiment("chain --quick --algos qhd --no-plot").exit_code, 0);
  const std::string written = read(out_ / "aggregate.json");

  const auto merged =
      experiment("chain --quick --algos qhd --finished-only --no-plot" + merge_earlier());
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_THAT(merged.output, HasSubstr("qhd on Chain-10 seed 1 has total_steps = 1.0"));
  EXPECT_THAT(merged.output, HasSubstr("cannot be merged"));
  EXPECT_EQ(read(out_ / "aggregate.json"), written);
}

TEST_F(MergedSittings, RefuseAnAggregateOfOtherSizes) {
  ASSERT_EQ(experiment("chain --quick --algos bqhd --seeds 1 --no-plot").exit_code, 0);
  const auto merged = experiment(
      "chain --quick --algos qhd,bqhd --seeds 1 --finished-only "
      "--no-plot" +
      merge_earlier());
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_THAT(merged.output, HasSubstr("its seeds is 2, this run's is 1"));
}

TEST_F(MergedSittings, RefuseAFileThatIsNoAggregate) {
  std::ofstream(dir_ / "broken.json") << "{\"groups\": [";
  std::ofstream(dir_ / "other.json") << "{\"rows\": []}";
  for (const auto& [file, message] :
       {std::pair{"broken.json", "is not JSON"}, std::pair{"other.json", "no \"groups\""}}) {
    const auto merged = experiment("chain --quick --algos qhd --finished-only --no-plot --merge '" +
                                   (dir_ / file).string() + "'");
    EXPECT_EQ(merged.exit_code, 1) << file;
    EXPECT_THAT(merged.output, HasSubstr(message)) << file;
  }
  EXPECT_FALSE(fs::exists(out_ / "aggregate.json"));
}

TEST_F(MergedSittings, RefuseAnExperimentWhosePlotsNeedTheLearningCurves) {
  const auto merged = experiment("fig8a --quick --finished-only --no-plot" + merge_earlier());
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_THAT(merged.output, HasSubstr("plots learning curves"));
  EXPECT_FALSE(fs::exists(out_ / "aggregate.json"));
}

TEST_F(ExperimentDirectory, RejectsAnAlgorithmTheExperimentDoesNotRunBeforeAnyTrial) {
  const auto result = experiment("fig8a --quick --algos bqhd,ddqn");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("experiment 'fig8a' has no algorithm 'ddqn'"));
  EXPECT_FALSE(fs::exists(out_ / "trials"));
}

TEST_F(ExperimentDirectory, NamesTheKnownExperimentsForAnUnknownOne) {
  const auto result = experiment("fig99");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, ::testing::AllOf(HasSubstr("no experiment 'fig99'"),
                                              HasSubstr("cartpole"), HasSubstr("table2")));
}

}  // namespace
}  // namespace hdrl

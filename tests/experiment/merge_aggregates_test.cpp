// Merging two sittings' aggregates of one experiment: the union of their configurations in the
// experiment's order where they agree, a refusal where their results or sizes differ.

#include "hdrl/experiment/merge_aggregates.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hdrl/error.hpp"
#include "synthetic_results.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

class TwoSittingsMerged : public ::testing::Test {
 protected:
  Aggregate aggregate_of(const std::string& algo, double wall = 1.0) const {
    std::vector<TrialResult> results = testing::synthetic_results(spec_, wall);
    std::erase_if(results, [&](const TrialResult& result) { return result.trial.algo != algo; });
    return aggregate(spec_, results, true);
  }

  std::string refusal(const Aggregate& newer, const Aggregate& earlier) const {
    try {
      merge_aggregates(spec_, newer, earlier, "earlier.json");
    } catch (const Error& e) {
      return e.what();
    }
    return "no refusal";
  }

  ExperimentSpec spec_ = testing::small_chain_experiment();
};

TEST_F(TwoSittingsMerged, GiveTheAggregateOfOneRunOfAllTheirConfigurations) {
  // bqhd's sitting came later; the merge has the experiment's order, qhd first.
  const Aggregate merged =
      merge_aggregates(spec_, aggregate_of("bqhd"), aggregate_of("qhd"), "earlier.json");
  EXPECT_EQ(merged, aggregate(spec_, testing::synthetic_results(spec_), true));
  EXPECT_TRUE(merged.left_out.empty());
}

TEST_F(TwoSittingsMerged, KeepTheNewerGroupWhereBothHaveOneThoughTheirTimesDiffer) {
  const Aggregate newer = aggregate_of("qhd", 2.0);
  const Aggregate merged = merge_aggregates(spec_, newer, aggregate_of("qhd", 1.0), "earlier.json");
  EXPECT_EQ(merged, newer);
  ASSERT_EQ(merged.left_out.size(), 1U);
  EXPECT_EQ(merged.left_out[0].algo, "bqhd");
}

TEST_F(TwoSittingsMerged, RefuseAResultThatDiffersForTheSameSeed) {
  Aggregate earlier = aggregate_of("qhd");
  earlier.groups[0].metrics.at("total_steps").values[1] = 1.0;
  const std::string message = refusal(aggregate_of("qhd"), earlier);
  EXPECT_THAT(message, HasSubstr("earlier.json: qhd on Chain-10 seed 1 has total_steps = 1.0, "
                                 "this run has 31.0"));
  EXPECT_THAT(message, HasSubstr("cannot be merged"));
}

TEST_F(TwoSittingsMerged, RefuseAnAggregateOfOtherSizes) {
  Aggregate earlier = aggregate_of("bqhd");
  earlier.seeds = 3;
  EXPECT_THAT(refusal(aggregate_of("qhd"), earlier),
              HasSubstr("earlier.json: its seeds is 3, this run's is 2"));
  earlier = aggregate_of("bqhd");
  earlier.solve->count = 5;
  EXPECT_THAT(refusal(aggregate_of("qhd"), earlier),
              HasSubstr("its solve is {\"count\":5,\"return\":1.0}"));
}

TEST_F(TwoSittingsMerged, TakeOnlyTheNamedAlgorithmsFromTheEarlierSitting) {
  const Aggregate merged = merge_aggregates(
      spec_, aggregate_of("qhd"), only_algorithms(aggregate_of("bqhd"), {"qhd"}), "earlier.json");
  ASSERT_EQ(merged.groups.size(), 1U);
  EXPECT_EQ(merged.groups[0].algo, "qhd");
  ASSERT_EQ(merged.left_out.size(), 1U);
  EXPECT_EQ(merged.left_out[0].algo, "bqhd");
  EXPECT_EQ(only_algorithms(aggregate_of("bqhd"), {}).groups.size(), 1U);
}

TEST_F(TwoSittingsMerged, RefuseTheHeldOutSeedsResultsBesideTheTuningSeeds) {
  Aggregate held_out = aggregate_of("bqhd");
  held_out.first_seed = 100;
  EXPECT_THAT(refusal(aggregate_of("qhd"), held_out),
              HasSubstr("earlier.json: its first_seed is 100, this run's is null"));
}

TEST_F(TwoSittingsMerged, RefuseAnExperimentWhosePlotsNeedTheLearningCurves) {
  spec_.plots.push_back("return_vs_episode");
  EXPECT_THAT(refusal(aggregate_of("qhd"), aggregate_of("bqhd")),
              HasSubstr("plots learning curves, which earlier.json does not carry"));
}

}  // namespace
}  // namespace hdrl

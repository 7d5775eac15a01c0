// aggregate.json read back into the typed aggregate: unchanged through a round trip, the
// committed results read as they were written, and a damaged file named with what is wrong.

#include "hdrl/experiment/aggregate_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "hdrl/error.hpp"
#include "synthetic_results.hpp"

namespace hdrl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kResults = fs::path(HDRL_SOURCE_DIR) / "docs" / "results";

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string error_of(const nlohmann::json& json) {
  return testing::error_of([&] { aggregate_from_json(json); });
}

TEST(AggregateJson, GivesBackTheSameAggregate) {
  const ExperimentSpec spec = testing::small_chain_experiment();
  const Aggregate aggregate = hdrl::aggregate(spec, testing::synthetic_results(spec), true);
  ASSERT_EQ(aggregate.groups.size(), 2U);
  EXPECT_EQ(aggregate_from_json(to_json(aggregate)), aggregate);
  EXPECT_EQ(aggregate_from_json(nlohmann::json::parse(to_json(aggregate).dump(2))), aggregate);
}

TEST(AggregateJson, KeepsAnUndefinedDeviationUndefined) {
  ExperimentSpec spec = testing::small_chain_experiment();
  spec.seeds = 1;
  const Aggregate aggregate = hdrl::aggregate(spec, testing::synthetic_results(spec), false);
  const nlohmann::json json = to_json(aggregate);
  EXPECT_TRUE(json["groups"][0]["metrics"]["final_return"]["sd"].is_null());
  EXPECT_FALSE(aggregate_from_json(json).groups[0].metrics.at("final_return").spread.sd);
}

TEST(AggregateJson, WritesBackTheCommittedChainResultsByteForByte) {
  const fs::path file = kResults / "chain" / "aggregate.json";
  const Aggregate aggregate = read_aggregate(file);
  // Six algorithms and the zoo variant's two at ten lengths, each either aggregated or named as
  // left out.
  EXPECT_EQ(aggregate.groups.size() + aggregate.left_out.size(), (6U + 2U) * 10U);
  EXPECT_EQ(to_json(aggregate).dump(2) + "\n", text_of(file));
}

TEST(AggregateJson, ReadsTheAggregateOfAnOlderVersionWithoutAlgosEnvsAndLeftOut) {
  const fs::path file = kResults / "cartpole" / "aggregate.json";
  const nlohmann::json json = nlohmann::json::parse(text_of(file));
  ASSERT_FALSE(json.contains("algos"));
  const Aggregate aggregate = read_aggregate(file);
  EXPECT_TRUE(aggregate.algos.empty());
  EXPECT_TRUE(aggregate.left_out.empty());
  EXPECT_EQ(aggregate.episodes, json["episodes"].get<long long>());
  EXPECT_EQ(to_json(aggregate)["groups"], json["groups"]);
}

class DamagedAggregate : public ::testing::Test {
 protected:
  nlohmann::json json_ =
      to_json(hdrl::aggregate(testing::small_chain_experiment(),
                              testing::synthetic_results(testing::small_chain_experiment()), true));
};

TEST_F(DamagedAggregate, WithoutGroupsIsNoAggregate) {
  json_.erase("groups");
  EXPECT_THAT(error_of(json_), HasSubstr("not an experiment's aggregate (no \"groups\")"));
}

TEST_F(DamagedAggregate, NamesAGroupWhoseAlgorithmIsNotText) {
  json_["groups"][1]["algo"] = 7;
  EXPECT_THAT(error_of(json_), HasSubstr("a group's \"algo\" is not text"));
}

TEST_F(DamagedAggregate, NamesTheGroupAndMetricThatIsNotASpread) {
  json_["groups"][0]["metrics"]["final_return"]["sd"] = "wide";
  EXPECT_THAT(error_of(json_), HasSubstr("qhd on Chain-10's final_return is not a spread"));
}

TEST_F(DamagedAggregate, NamesAGroupWithMoreTrialsThanSeeds) {
  json_["groups"][0]["trials"] = 3;
  EXPECT_THAT(error_of(json_), HasSubstr("qhd on Chain-10's trials are not as many as its seeds"));
}

TEST_F(DamagedAggregate, NamesAMissingSizeAsMalformed) {
  json_.erase("seeds");
  EXPECT_THAT(error_of(json_), HasSubstr("a malformed aggregate"));
}

class AggregateFile : public testing::ScratchDirectoryTest {};

TEST_F(AggregateFile, ThatIsNotJsonIsNamed) {
  // The second holds a number beyond double's range, which nlohmann reports as out_of_range.
  for (const char* text : {"{\"groups\": [", "{\"seeds\": 2E399}"}) {
    const std::string file = write_file("aggregate.json", text);
    EXPECT_THROW(
        try { read_aggregate(file); } catch (const Error& e) {
          EXPECT_THAT(e.what(), HasSubstr("'" + file + "' is not JSON"));
          throw;
        },
        Error)
        << text;
  }
}

TEST_F(AggregateFile, ThatIsNoAggregateIsNamed) {
  const std::string file = write_file("aggregate.json", "{\"rows\": []}");
  EXPECT_THROW(
      try { read_aggregate(file); } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr(file + ": not an experiment's aggregate"));
        throw;
      },
      Error);
}

TEST_F(AggregateFile, ThatIsMissingIsNamed) {
  EXPECT_THROW(read_aggregate(dir_ / "none.json"), Error);
}

}  // namespace
}  // namespace hdrl

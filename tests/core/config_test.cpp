#include "hdrl/config.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/error_of.hpp"
#include "../support/test_names.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

using testing::error_of;

TEST(Config, SetsEveryKindOfKeyFromItsTextForm) {
  Config config;
  apply_assignment(config, "dim=1234");
  apply_assignment(config, "gamma = 0.5");
  apply_assignment(config, "bias_phase=false");
  apply_assignment(config, "model_init=zero");
  apply_assignment(config, "obs_scale=2,2,20,3");
  EXPECT_EQ(config.dim, 1234);
  EXPECT_EQ(config.gamma, 0.5);
  EXPECT_FALSE(config.bias_phase);
  EXPECT_EQ(config.model_init, ModelInit::zero);
  EXPECT_EQ(config.obs_scale, (std::vector<double>{2, 2, 20, 3}));
  apply_assignment(config, "obs_scale=[1.5, 3]");
  EXPECT_EQ(config.obs_scale, (std::vector<double>{1.5, 3}));
}

TEST(Config, SetsTheTableOneSwitchesFromSetAndToml) {
  Config from_set;
  apply_assignment(from_set, "pre_encode=true");
  apply_assignment(from_set, "batch_encode=false");
  apply_assignment(from_set, "mask_draw=episode");
  apply_assignment(from_set, "stacked=false");
  EXPECT_NO_THROW(validate(from_set));
  Config from_toml;
  apply_toml_text(from_toml,
                  "pre_encode = true\nbatch_encode = false\nmask_draw = \"episode\"\n"
                  "stacked = false\n",
                  "switches.toml");
  EXPECT_EQ(from_toml, from_set);
  EXPECT_TRUE(from_set.pre_encode);
  EXPECT_FALSE(from_set.batch_encode);
  EXPECT_EQ(from_set.mask_draw, MaskDraw::per_episode);
  EXPECT_FALSE(from_set.stacked);
}

TEST(Config, RejectsABadTableOneSwitchNamingTheKey) {
  Config config;
  EXPECT_THAT(error_of([&] { apply_assignment(config, "mask_draw=sometimes"); }),
              HasSubstr("'mask_draw' = 'sometimes' is not one of step | episode"));
  EXPECT_THAT(error_of([&] { apply_assignment(config, "stacked=maybe"); }),
              HasSubstr("'stacked': 'maybe' is not true or false"));
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "pre_encode = 1\n", "a.toml"); }),
              HasSubstr("'pre_encode' needs true or false"));
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "batch_encode = \"no\"\n", "a.toml"); }),
              HasSubstr("'batch_encode' needs true or false"));
}

TEST(Config, RejectsAnUnknownKey) {
  Config config;
  EXPECT_THAT(error_of([&] { apply_assignment(config, "dimension=3"); }),
              HasSubstr("unknown config key 'dimension'"));
}

TEST(Config, RejectsAValueOfTheWrongType) {
  Config config;
  EXPECT_THAT(error_of([&] { apply_assignment(config, "dim=2000.5"); }),
              HasSubstr("'dim': '2000.5' is not an integer"));
  EXPECT_THAT(error_of([&] { apply_assignment(config, "gamma=high"); }), HasSubstr("not a number"));
  EXPECT_THAT(error_of([&] { apply_assignment(config, "bias_phase=yes"); }),
              HasSubstr("not true or false"));
  EXPECT_THAT(error_of([&] { apply_assignment(config, "nonsense"); }),
              HasSubstr("not of the form key=value"));
}

struct OutOfRange {
  const char* assignment;
  const char* message;
};

void PrintTo(const OutOfRange& range, std::ostream* out) {
  *out << range.assignment << " (expects \"" << range.message << "\")";
}

class ConfigRange : public ::testing::TestWithParam<OutOfRange> {};

TEST_P(ConfigRange, RejectsAValueOutsideTheKeysRange) {
  Config config;
  EXPECT_THAT(error_of([&] {
                apply_assignment(config, GetParam().assignment);
                validate(config);
              }),
              HasSubstr(GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    OutOfRange, ConfigRange,
    ::testing::Values(OutOfRange{"dim=0", "'dim' = 0 is outside [1"},
                      OutOfRange{"dim=-5", "'dim' = -5"},
                      OutOfRange{"mask_prob=0", "'mask_prob' = 0 is outside (0, 1]"},
                      OutOfRange{"mask_prob=1.5", "'mask_prob' = 1.5"},
                      OutOfRange{"prior_scale=-1", "'prior_scale' = -1"},
                      OutOfRange{"gamma=1.01", "'gamma'"},
                      OutOfRange{"learning_rate=0", "'learning_rate'"},
                      OutOfRange{"learning_rate=inf", "'learning_rate' = inf"},
                      OutOfRange{"learning_rate_final_ratio=1.5", "'learning_rate_final_ratio'"},
                      OutOfRange{"learning_rate_decay=-1", "'learning_rate_decay' = -1"},
                      OutOfRange{"prior_scale=inf", "'prior_scale' = inf"},
                      OutOfRange{"batch_size=0", "'batch_size'"},
                      OutOfRange{"model_init=uniform", "'model_init' = 'uniform' is not one of"},
                      OutOfRange{"resample=never", "'resample'"},
                      OutOfRange{"target_sync_unit=hours", "'target_sync_unit'"},
                      OutOfRange{"learning_starts_unit=hours", "'learning_starts_unit'"},
                      OutOfRange{"obs_scale=1,nan", "'obs_scale'"},
                      OutOfRange{"obs_scale=2,-1", "'obs_scale' holds -1, below 0"}),
    [](const ::testing::TestParamInfo<OutOfRange>& range) {
      return testing::camel_case(range.param.assignment);
    });

TEST(Config, ReadsKeysFromToml) {
  Config config;
  apply_toml_text(config,
                  "dim = 3000\nprior_scale = 63\nobs_scale = [2, 2, 20, 3]\nresample = \"step\"\n",
                  "test.toml");
  EXPECT_EQ(config.dim, 3000);
  EXPECT_EQ(config.prior_scale, 63.0);
  EXPECT_EQ(config.obs_scale, (std::vector<double>{2, 2, 20, 3}));
  EXPECT_EQ(config.resample, Resample::step);
}

TEST(Config, RejectsMalformedTomlWithItsPosition) {
  Config config;
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "dim = = 3\n", "bad.toml"); }),
              HasSubstr("bad.toml:1"));
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "dim = 3\n", "bad.toml"); }),
              HasSubstr("no error"));
}

TEST(Config, RejectsAnUnknownOrMistypedTomlKey) {
  Config config;
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "learning_rat = 0.1\n", "a.toml"); }),
              HasSubstr("unknown config key 'learning_rat'"));
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "dim = \"big\"\n", "a.toml"); }),
              HasSubstr("'dim' needs an integer"));
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "dim = 9.8e109\n", "a.toml"); }),
              HasSubstr("'dim' needs an integer"));
}

TEST(Config, AppliesTheSelectedAlgorithmsTableAfterTheTopLevelKeysAndSkipsTheOthers) {
  const std::vector<std::string_view> algorithms{"ddqn", "bdqn"};
  const std::string_view text =
      "learning_rate = 0.002\nepsilon_min = 0.5\n[ddqn]\nepsilon_min = 0.04\n"
      "[bdqn]\nensemble_size = 7\n";
  Config ddqn;
  apply_toml_text(ddqn, text, "zoo.toml", {.selected = "ddqn", .known = algorithms});
  EXPECT_EQ(ddqn.learning_rate, 0.002);
  EXPECT_EQ(ddqn.epsilon_min, 0.04);
  EXPECT_EQ(ddqn.ensemble_size, Config{}.ensemble_size);
  Config bdqn;
  apply_toml_text(bdqn, text, "zoo.toml", {.selected = "bdqn", .known = algorithms});
  EXPECT_EQ(bdqn.epsilon_min, 0.5);
  EXPECT_EQ(bdqn.ensemble_size, 7);
}

TEST(Config, RejectsATableThatNamesNoAlgorithmOrHoldsABadKey) {
  const std::vector<std::string_view> algorithms{"ddqn", "bdqn"};
  Config config;
  EXPECT_THAT(error_of([&] {
                apply_toml_text(config, "[dqn]\ndim = 3\n", "zoo.toml",
                                {.selected = "ddqn", .known = algorithms});
              }),
              HasSubstr("zoo.toml:1: table [dqn] names no algorithm (tables: ddqn, bdqn)"));
  // A typo in another algorithm's table is found even when that table is not applied.
  EXPECT_THAT(error_of([&] {
                apply_toml_text(config, "[bdqn]\nensemble_sise = 3\n", "zoo.toml",
                                {.selected = "ddqn", .known = algorithms});
              }),
              HasSubstr("unknown config key 'ensemble_sise'"));
  EXPECT_THAT(error_of([&] { apply_toml_text(config, "[ddqn]\ndim = 3\n", "zoo.toml"); }),
              HasSubstr("table [ddqn] names no algorithm (tables: none here)"));
}

TEST(Config, RejectsAMissingConfigFile) {
  Config config;
  EXPECT_THAT(error_of([&] { apply_toml_file(config, "no/such/file.toml"); }),
              HasSubstr("'no/such/file.toml' does not exist"));
}

TEST(Config, RecordsEveryKeyInJson) {
  const auto json = to_json(Config{});
  EXPECT_EQ(json.size(), config_keys().size());
  EXPECT_EQ(json.at("dim"), 2000);
  EXPECT_EQ(json.at("resample"), "episode");
}

TEST(Config, ReadsARecordedConfigWithoutALaterKeyAsTheBuildsBeforeItRan) {
  Config episodes;
  set_key(episodes, "learning_starts_unit", "episodes");
  nlohmann::json recorded = to_json(episodes);
  recorded.erase("learning_starts_unit");
  EXPECT_EQ(config_from_json(recorded).learning_starts_unit, CountUnit::steps);
}

// The keys of the first checkpoints' configs. A key added since must say what a record without it
// meant, or every older checkpoint stops resuming.
TEST(Config, GivesEveryKeyAddedSinceTheFirstCheckpointsTheValueItsAbsenceMeant) {
  const std::string first_keys =
      " dim ensemble_size prior_scale prior_unit mask_prob model_init bias_phase resample"
      " learning_rate gamma batch_size learning_starts train_every gradient_steps target_sync"
      " target_sync_unit replay_capacity epsilon_start epsilon_decay epsilon_min obs_scale"
      " hidden_sizes max_grad_norm threads pre_encode batch_encode mask_draw stacked ";
  for (const auto& key : config_keys()) {
    if (first_keys.find(fmt::format(" {} ", key.name)) != std::string::npos) continue;
    EXPECT_FALSE(key.value_before_key.empty()) << key.name;
    Config config;
    EXPECT_NO_THROW(set_key(config, key.name, key.value_before_key)) << key.name;
  }
}

TEST(Config, RejectsARecordedConfigWithoutAKeyThatEveryRecordHolds) {
  nlohmann::json recorded = to_json(Config{});
  recorded.erase("gamma");
  EXPECT_THAT(error_of([&] { config_from_json(recorded); }),
              HasSubstr("the recorded config lacks key 'gamma'"));
}

}  // namespace
}  // namespace hdrl

#include "hdrl/envs/rollout.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "hdrl/error.hpp"

namespace hdrl {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

std::string rollout(const std::string& env, const std::string& input,
                    const EnvOptions& options = {}) {
  std::istringstream in(input);
  std::ostringstream out;
  run_rollout(env, options, in, out);
  return out.str();
}

// The message of the hdrl::Error a bad input raises, and what was written before it.
struct Failure {
  std::string message;
  std::string output;
};

Failure failed_rollout(const std::string& env, const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out;
  try {
    run_rollout(env, {}, in, out);
  } catch (const Error& e) {
    return {e.what(), out.str()};
  }
  ADD_FAILURE() << "no error for " << input;
  return {};
}

TEST(Rollout, WritesOneLinePerEpisodeWithPythonStyleNumbers) {
  // Chain-3: values are small whole numbers, so the text is predictable.
  const std::string output = rollout("Chain-3", R"({"seed": 0, "steps": [{"action": 1}]})"
                                                "\n");
  EXPECT_EQ(output,
            R"({"initial_state":[2.0],"initial_obs":[1.0,1.0,0.0],"steps":[{"obs":[1.0,1.0,1.0],)"
            R"("state":[3.0],"reward":0.0,"terminated":false,"truncated":false}]})"
            "\n");
}

TEST(Rollout, WritesFloat32ObservationsWidenedToDoubleAndStatesAsShortestDoubles) {
  const json line = json::parse(rollout(
      "CartPole-v1", R"({"seed": 0, "initial_state": [0.03, 0.1, 0.0, 0.0], "steps": []})"));
  // float32(0.03) printed as a double, as Python prints float(np.float32(0.03)).
  EXPECT_EQ(line.at("initial_obs").at(0).dump(), "0.029999999329447746");
  EXPECT_EQ(line.at("initial_state").at(0).dump(), "0.03");
}

TEST(Rollout, ResetsWithTheSeedUnlessAnInitialStateIsGiven) {
  const json drawn = json::parse(rollout("CartPole-v1", R"({"seed": 0, "steps": []})"));
  EXPECT_EQ(drawn.at("initial_state").at(0).get<double>(), 0.013696168732145436);
  const json set = json::parse(
      rollout("CartPole-v1",
              R"({"seed": 0, "initial_state": [1, 2, 0.1, 0.2], "steps": [{"action": 0}]})"));
  EXPECT_EQ(set.at("initial_state"), json::parse("[1.0, 2.0, 0.1, 0.2]"));
  EXPECT_EQ(set.at("steps").at(0).at("state").at(0).get<double>(), 1.0 + 0.02 * 2.0);
}

TEST(Rollout, IgnoresExtraFieldsAndBlankLines) {
  const std::string output =
      rollout("MountainCar-v0",
              "\n"
              R"({"env": "x", "seed": 1, "steps": [{"action": 2, "obs": [9]}], "n": 3})"
              "\n\n"
              R"({"seed": 2, "steps": []})"
              "\n");
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 2);
}

TEST(Rollout, EnvironmentOptionsApply) {
  const json line = json::parse(rollout("CartPole-v1", R"({"seed": 3, "steps": [{"action": 1}]})",
                                        {{"sutton_barto_reward", "true"}}));
  EXPECT_EQ(line.at("steps").at(0).at("reward").get<double>(), 0.0);
}

TEST(RolloutErrors, MalformedJsonNamesTheLineAndKeepsEarlierOutput) {
  const Failure failure = failed_rollout("CartPole-v1", "{\"seed\": 0, \"steps\": []}\n{seed\n");
  EXPECT_THAT(failure.message, StartsWith("line 2: malformed JSON"));
  EXPECT_THAT(failure.output, StartsWith("{\"initial_state\""));
  EXPECT_EQ(std::count(failure.output.begin(), failure.output.end(), '\n'), 1);
}

TEST(RolloutErrors, ANumberBeyondDoublesRangeIsMalformedJson) {
  EXPECT_THAT(failed_rollout("CartPole-v1", "2E399").message,
              StartsWith("line 1: malformed JSON: number overflow"));
}

TEST(RolloutErrors, AMissingOrNegativeSeedIsNamed) {
  EXPECT_EQ(failed_rollout("CartPole-v1", R"({"steps": []})").message, "line 1: missing \"seed\"");
  EXPECT_THAT(failed_rollout("CartPole-v1", R"({"seed": -1, "steps": []})").message,
              HasSubstr("seed -1 is not a non-negative integer"));
}

TEST(RolloutErrors, MissingStepsAreNamed) {
  EXPECT_EQ(failed_rollout("CartPole-v1", R"({"seed": 0})").message, "line 1: missing \"steps\"");
}

TEST(RolloutErrors, AnInitialStateOfTheWrongLengthNamesBothLengths) {
  EXPECT_EQ(failed_rollout("CartPole-v1", R"({"seed": 0, "initial_state": [1, 2, 3], "steps": []})")
                .message,
            "line 1: initial_state has 3 values, CartPole-v1's state has 4");
}

TEST(RolloutErrors, AnInitialStateOnLunarLanderIsRefusedWithTheWayToReplayIt) {
  const Failure failure =
      failed_rollout("LunarLander-v3",
                     "{\"seed\": 0, \"steps\": []}\n"
                     "{\"seed\": 0, \"initial_state\": [0, 0, 0, 0, 0, 0, 0, 0], \"steps\": []}");
  EXPECT_EQ(failure.message,
            "line 2: LunarLander-v3 cannot restore a state, so initial_state is not accepted; "
            "replay the episode from its seed alone");
  EXPECT_THAT(failure.output, StartsWith("{\"initial_state\"")) << "line 1 stays written";
}

TEST(RolloutErrors, AnActionOutOfRangeNamesTheLineTheStepAndTheSpace) {
  EXPECT_EQ(failed_rollout("CartPole-v1", R"({"seed": 0, "steps": [{"action": 1}, {"action": 5}]})")
                .message,
            "line 1: step 2: action 5 is outside CartPole-v1's action space {0, 1}");
  EXPECT_THAT(failed_rollout("Acrobot-sparse", R"({"seed": 0, "steps": [{"action": 99999999999}]})")
                  .message,
              HasSubstr("action 99999999999 is outside Acrobot-sparse's action space {0, 1, 2}"));
  EXPECT_THAT(failed_rollout("Chain-5", R"({"seed": 0, "steps": [{"action": -1}]})").message,
              HasSubstr("action -1 is outside Chain-5's action space {0, 1}"));
}

TEST(RolloutErrors, ANonIntegerActionIsNamed) {
  EXPECT_THAT(failed_rollout("CartPole-v1", R"({"seed": 0, "steps": [{"action": 1.5}]})").message,
              HasSubstr("step 1: action 1.5 is not an integer"));
  EXPECT_THAT(failed_rollout("CartPole-v1", R"({"seed": 0, "steps": [{"action": "1"}]})").message,
              HasSubstr("action \"1\" is not an integer"));
  EXPECT_THAT(failed_rollout("CartPole-v1", R"({"seed": 0, "steps": [{}]})").message,
              HasSubstr("step 1: missing \"action\""));
}

TEST(RolloutErrors, AnUnknownEnvironmentFailsBeforeReadingInput) {
  EXPECT_THAT([] { rollout("Pendulum-v1", ""); },
              ThrowsMessage<Error>(HasSubstr("unknown environment 'Pendulum-v1'")));
}

}  // namespace
}  // namespace hdrl

// Gymnasium's LunarLander rules in float64: the generator's draws, the engines' impulses, the
// observation, the reward and termination. The Box2D side is in lunar_lander_world.cpp.

#include "hdrl/envs/lunar_lander.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "checks.hpp"
#include "factories.hpp"
#include "hdrl/error.hpp"
#include "lunar_lander_world.hpp"
#include "option_reader.hpp"
#include "scene_shapes.hpp"

namespace hdrl {

namespace {

using envs_detail::lunar_lander::BodyState;
using envs_detail::lunar_lander::kChunks;
using envs_detail::lunar_lander::kFps;
using envs_detail::lunar_lander::kH;
using envs_detail::lunar_lander::kHelipadY;
using envs_detail::lunar_lander::kLegDown;
using envs_detail::lunar_lander::kScale;
using envs_detail::lunar_lander::kW;
using envs_detail::lunar_lander::World;

constexpr double kMainEnginePower = 13.0;
constexpr double kSideEnginePower = 0.6;
constexpr double kInitialRandom = 1000.0;     // N
constexpr double kSideEngineHeight = 14.0;    // px
constexpr double kSideEngineAway = 12.0;      // px
constexpr double kMainEngineYLocation = 4.0;  // px
constexpr double kMainEngineFuel = 0.30;      // reward per step of the main engine at full power
constexpr double kSideEngineFuel = 0.03;
constexpr double kCrashReward = -100.0;
// LunarLander-touchdown's goal pays what the other readings pay for rest.
constexpr double kTouchdownReward = kLunarLanderAtRestReward;
constexpr std::int64_t kWindIndexLow = -9999, kWindIndexHigh = 9999;

enum Action { kNoop = 0, kLeftEngine = 1, kMainEngine = 2, kRightEngine = 3 };

// Gymnasium's height smoothing: the factor is 0.33, not 1/3, and index -1 is Python's last
// element, so the first vertex averages in the twelfth height, as the last one does.
std::array<double, kChunks> smooth_terrain(std::array<double, kChunks + 1> heights) {
  for (int i = kChunks / 2 - 2; i <= kChunks / 2 + 2; ++i) heights[i] = kHelipadY;
  std::array<double, kChunks> smooth{};
  for (int i = 0; i < kChunks; ++i) {
    const double before = heights[i == 0 ? kChunks : i - 1];
    smooth[i] = 0.33 * (before + heights[i] + heights[i + 1]);
  }
  return smooth;
}

// Gymnasium's wind and turbulence profile: a smooth, non-periodic function of the step index.
double gust(std::int64_t index, double power) {
  const auto k = static_cast<double>(index);
  return std::tanh(std::sin(0.02 * k) + std::sin(std::numbers::pi * 0.01 * k)) * power;
}

}  // namespace

// The world and what Gymnasium keeps beside it for one episode. It is allocated once per
// environment and refilled on every reset: a b2World holds its 100 KB stack allocator inline,
// and a fresh allocation per episode made the heap shrink and regrow on every reset, which cost
// ten times as much as building the world.
struct LunarLander::Episode {
  std::optional<World> world;              // none before the first reset
  std::optional<double> previous_shaping;  // none before the hidden step
  std::int64_t wind_index = 0, torque_index = 0;
  Observation observation;
};

LunarLander::LunarLander(LunarLanderConfig config, std::string name)
    : config_(config), name_(std::move(name)), episode_(std::make_unique<Episode>()) {
  constexpr auto kTwoPi = static_cast<float>(2 * std::numbers::pi);
  observation_space_.low = {-2.5F, -2.5F, -10.0F, -10.0F, -kTwoPi, -10.0F, -0.0F, -0.0F};
  observation_space_.high = {2.5F, 2.5F, 10.0F, 10.0F, kTwoPi, 10.0F, 1.0F, 1.0F};
}

LunarLander::~LunarLander() = default;

Observation LunarLander::reset(std::optional<std::uint64_t> seed) {
  Pcg64& rng = envs_detail::reset_generator(rng_, seed);
  draws_ = {};
  // Gymnasium's order: twelve heights, the push (x then y), then the wind phases.
  for (double& height : draws_.heights) height = rng.uniform(0.0, kH / 2);
  draws_.terrain_y = smooth_terrain(draws_.heights);
  draws_.force_x = rng.uniform(-kInitialRandom, kInitialRandom);
  draws_.force_y = rng.uniform(-kInitialRandom, kInitialRandom);
  if (config_.enable_wind) {
    draws_.wind_index = rng.integers(kWindIndexLow, kWindIndexHigh);
    draws_.torque_index = rng.integers(kWindIndexLow, kWindIndexHigh);
  }

  // A fresh world every episode, as Gymnasium v3 builds one, so that no state leaks across.
  Episode& episode = *episode_;
  episode.world.emplace(config_.gravity, draws_.terrain_y);
  episode.previous_shaping.reset();
  episode.wind_index = draws_.wind_index;
  episode.torque_index = draws_.torque_index;
  // A force, not an impulse: it acts during the hidden step's world step only.
  episode.world->apply_force_to_lander(draws_.force_x, draws_.force_y);
  return advance(kNoop).observation;
}

StepResult LunarLander::step(int action) {
  require_episode("step");
  envs_detail::check_action(action_space_, action, name_);
  return advance(action);
}

StepResult LunarLander::advance(int action) {
  Episode& episode = *episode_;
  World& world = *episode.world;
  Pcg64& rng = *rng_;

  if (config_.enable_wind && !world.leg_contact(0) && !world.leg_contact(1)) {
    world.apply_force_to_lander(gust(episode.wind_index++, config_.wind_power), 0.0);
    world.apply_torque_to_lander(gust(episode.torque_index++, config_.turbulence_power));
  }

  const BodyState before = world.lander();
  const double tip[2] = {std::sin(before.angle), std::cos(before.angle)};
  const double side[2] = {-tip[1], tip[0]};
  // Drawn on every step, whether or not an engine fires, so the stream never depends on actions.
  double dispersion[2];
  dispersion[0] = rng.uniform(-1.0, 1.0) / kScale;
  dispersion[1] = rng.uniform(-1.0, 1.0) / kScale;

  double main_power = 0.0;
  if (action == kMainEngine) {
    main_power = 1.0;
    const double along = kMainEngineYLocation / kScale + 2 * dispersion[0];
    const double ox = tip[0] * along + side[0] * dispersion[1];
    const double oy = -tip[1] * along - side[1] * dispersion[1];
    world.apply_impulse_to_lander(-ox * kMainEnginePower * main_power,
                                  -oy * kMainEnginePower * main_power, before.x + ox,
                                  before.y + oy);
  }

  double side_power = 0.0;
  if (action == kLeftEngine || action == kRightEngine) {
    const double direction = action - 2;
    side_power = 1.0;
    const double across = 3 * dispersion[1] + direction * kSideEngineAway / kScale;
    const double ox = tip[0] * dispersion[0] + side[0] * across;
    const double oy = -tip[1] * dispersion[0] - side[1] * across;
    // Gymnasium's lever arm: the literal 17 px sideways but SIDE_ENGINE_HEIGHT (14 px) upward.
    world.apply_impulse_to_lander(
        -ox * kSideEnginePower * side_power, -oy * kSideEnginePower * side_power,
        before.x + ox - tip[0] * 17 / kScale, before.y + oy + tip[1] * kSideEngineHeight / kScale);
  }

  world.step();

  const BodyState after = world.lander();
  const double s[8] = {
      (after.x - kW / 2) / (kW / 2),
      (after.y - (kHelipadY + kLegDown / kScale)) / (kH / 2),
      after.vx * (kW / 2) / kFps,
      after.vy * (kH / 2) / kFps,
      after.angle,
      20.0 * after.angular_velocity / kFps,
      world.leg_contact(0) ? 1.0 : 0.0,
      world.leg_contact(1) ? 1.0 : 0.0,
  };
  episode.observation.clear();
  for (const double value : s) episode.observation.push_back(static_cast<float>(value));

  // The reward comes from the float64 values, never from the float32 observation.
  const double shaping = -100 * std::sqrt(s[0] * s[0] + s[1] * s[1]) -
                         100 * std::sqrt(s[2] * s[2] + s[3] * s[3]) - 100 * std::abs(s[4]) +
                         10 * s[6] + 10 * s[7];
  double reward = episode.previous_shaping ? shaping - *episode.previous_shaping : 0.0;
  episode.previous_shaping = shaping;
  reward -= main_power * kMainEngineFuel;
  reward -= side_power * kSideEngineFuel;

  bool terminated = false;
  if (world.hull_touched_moon() || std::abs(s[0]) >= 1.0) {
    terminated = true;
    reward = kCrashReward;
  }
  // Checked second, so that coming to rest wins over a touch of the hull.
  const bool at_rest = !world.lander_awake();
  if (at_rest) {
    terminated = true;
    reward = kLunarLanderAtRestReward;
  }
  switch (config_.reward) {
    case LunarLanderConfig::Reward::shaped:
      break;
    case LunarLanderConfig::Reward::sparse:
      reward = at_rest ? kLunarLanderAtRestReward : 0.0;
      break;
    case LunarLanderConfig::Reward::sparse_crash:
      if (!terminated) reward = 0.0;  // a terminating step already pays -100 or +100
      break;
    case LunarLanderConfig::Reward::touchdown: {
      const bool failed = terminated && !at_rest;  // a crash, or off the screen
      // At rest counts too: a leg resting across a vertex of the terrain can read no contact.
      const bool touched_down =
          at_rest || (!failed && world.leg_contact(0) && world.leg_contact(1));
      terminated = terminated || touched_down;
      reward = touched_down ? kTouchdownReward : 0.0;
      break;
    }
  }
  const StepInfo info{.landed = at_rest, .crashed = world.hull_touched_moon() && !at_rest};
  return {episode.observation, reward, terminated, false, info};
}

std::vector<double> LunarLander::state() const {
  require_episode("state");
  const World& world = *episode_->world;
  const BodyState body = world.lander();
  return {body.x,
          body.y,
          body.angle,
          body.vx,
          body.vy,
          body.angular_velocity,
          world.leg_contact(0) ? 1.0 : 0.0,
          world.leg_contact(1) ? 1.0 : 0.0};
}

Observation LunarLander::current_observation() const {
  require_episode("current_observation");
  return episode_->observation;
}

Scene LunarLander::scene() const {
  require_episode("scene");
  constexpr double kChunkWidth = kW / (kChunks - 1);
  constexpr double kFlagPole = 50 / kScale;
  constexpr double kPixel = 1 / kScale;
  constexpr Colour kBodyFill{128, 102, 230}, kBodyOutline{77, 77, 128};
  Scene scene{
      .left = 0.0, .right = kW, .bottom = 0.0, .top = kH, .background = envs_detail::kWhite};
  // One polygon for the sky, where Gymnasium has one per chunk: adjacent smoothed polygons
  // would leave faint seams.
  Polygon sky{.points = {{0.0, kH}}, .fill = envs_detail::kBlack};
  for (int i = 0; i < kChunks; ++i) sky.points.push_back({kChunkWidth * i, draws_.terrain_y[i]});
  sky.points.push_back({kW, kH});
  scene.shapes.emplace_back(std::move(sky));
  for (std::vector<Point>& outline : episode_->world->body_outlines()) {
    scene.shapes.emplace_back(
        Polygon{.points = std::move(outline), .fill = kBodyFill, .outline = kBodyOutline});
  }
  // The helipad lies between the chunks' vertices around the middle.
  for (const int vertex : {kChunks / 2 - 1, kChunks / 2 + 1}) {
    const double x = kChunkWidth * vertex;
    const double top = kHelipadY + kFlagPole;
    scene.shapes.emplace_back(Polyline{
        .points = {{x, kHelipadY}, {x, top}}, .width = kPixel, .colour = envs_detail::kWhite});
    scene.shapes.emplace_back(
        Polygon{.points = {{x, top}, {x, top - 10 * kPixel}, {x + 25 * kPixel, top - 5 * kPixel}},
                .fill = envs_detail::kFlagYellow});
  }
  return scene;
}

void LunarLander::require_episode(const char* operation) const {
  if (!episode_->world) throw Error(fmt::format("{}: {} before the first reset", name_, operation));
}

std::unique_ptr<Env> envs_detail::make_lunar_lander(const std::string& name,
                                                    const EnvOptions& options,
                                                    LunarLanderConfig::Reward reward) {
  OptionReader reader(name, options);
  LunarLanderConfig config;
  config.reward = reward;
  config.gravity = reader.take_double("gravity", config.gravity);
  // Gymnasium asserts the same open interval.
  if (!(config.gravity > -12.0 && config.gravity < 0.0)) {
    reader.reject("gravity", *reader.take("gravity"), "between -12 and 0 (exclusive)");
  }
  config.enable_wind = reader.take_bool("enable_wind", config.enable_wind);
  // Gymnasium ignores them silently without wind; a user who sets one expects wind.
  for (const char* key : {"wind_power", "turbulence_power"}) {
    if (reader.take(key) && !config.enable_wind) {
      throw Error(fmt::format("{}: option {} needs enable_wind=true", name, key));
    }
  }
  config.wind_power = reader.take_double("wind_power", config.wind_power);
  config.turbulence_power = reader.take_double("turbulence_power", config.turbulence_power);
  reader.finish();
  return std::make_unique<LunarLander>(config, name);
}

}  // namespace hdrl

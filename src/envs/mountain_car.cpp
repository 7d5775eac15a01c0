#include "hdrl/envs/mountain_car.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "checks.hpp"
#include "factories.hpp"
#include "option_reader.hpp"
#include "scene_shapes.hpp"

namespace hdrl {
namespace {

constexpr const char* kMountainCarName = "MountainCar-v0";

constexpr double kMinPosition = -1.2;
constexpr double kMaxPosition = 0.6;
constexpr double kMaxSpeed = 0.07;
constexpr double kGoalPosition = 0.5;
constexpr double kForce = 0.001;
constexpr double kHillGravity = 0.0025;

}  // namespace

MountainCar::MountainCar(MountainCarConfig config) : config_(config) {
  observation_space_.low = {static_cast<float>(kMinPosition), static_cast<float>(-kMaxSpeed)};
  observation_space_.high = {static_cast<float>(kMaxPosition), static_cast<float>(kMaxSpeed)};
}

Observation MountainCar::reset(std::optional<std::uint64_t> seed) {
  Pcg64& rng = envs_detail::reset_generator(rng_, seed);
  position_ = rng.uniform(-0.6, -0.4);
  velocity_ = 0.0;
  return current_observation();
}

StepResult MountainCar::step(int action) {
  envs_detail::check_action(action_space_, action, kMountainCarName);
  // Gymnasium sums the bracket before adding it to the velocity.
  velocity_ = velocity_ + ((action - 1) * kForce + std::cos(3 * position_) * (-kHillGravity));
  velocity_ = std::clamp(velocity_, -kMaxSpeed, kMaxSpeed);
  position_ = position_ + velocity_;
  position_ = std::clamp(position_, kMinPosition, kMaxPosition);
  // The car stops dead against the left wall.
  if (position_ == kMinPosition && velocity_ < 0) velocity_ = 0.0;
  const bool terminated = position_ >= kGoalPosition && velocity_ >= config_.goal_velocity;
  return {current_observation(), -1.0, terminated, false, {.goal_reached = terminated}};
}

std::vector<double> MountainCar::state() const { return {position_, velocity_}; }

void MountainCar::set_state(std::span<const double> state) {
  envs_detail::check_state_size(state, 2, kMountainCarName);
  position_ = state[0];
  velocity_ = state[1];
}

Scene MountainCar::scene() const {
  // Gymnasium's sizes in its 600 px wide picture of the valley, in position units.
  constexpr double kUnitsPerPixel = (kMaxPosition - kMinPosition) / 600;
  constexpr double kClearance = 10 * kUnitsPerPixel;
  constexpr double kCarHalfWidth = 20 * kUnitsPerPixel, kCarHeight = 20 * kUnitsPerPixel;
  constexpr double kFlagPole = 50 * kUnitsPerPixel;
  constexpr int kHillPoints = 100;
  const auto height = [](double position) { return std::sin(3 * position) * 0.45 + 0.55; };
  using envs_detail::kBlack;
  Scene scene{
      .left = kMinPosition, .right = kMaxPosition, .bottom = 0.0, .top = 400 * kUnitsPerPixel};

  Polyline hill{.width = kUnitsPerPixel, .colour = kBlack};
  for (int i = 0; i < kHillPoints; ++i) {
    const double x = kMinPosition + (kMaxPosition - kMinPosition) * i / (kHillPoints - 1);
    hill.points.push_back({x, height(x)});
  }
  scene.shapes.emplace_back(std::move(hill));

  const double flag_bottom = height(kGoalPosition);
  const double flag_top = flag_bottom + kFlagPole;
  scene.shapes.emplace_back(
      Polyline{.points = {{kGoalPosition, flag_bottom}, {kGoalPosition, flag_top}},
               .width = kUnitsPerPixel,
               .colour = kBlack});
  scene.shapes.emplace_back(
      Polygon{.points = {{kGoalPosition, flag_top},
                         {kGoalPosition, flag_top - 10 * kUnitsPerPixel},
                         {kGoalPosition + 25 * kUnitsPerPixel, flag_top - 5 * kUnitsPerPixel}},
              .fill = envs_detail::kFlagYellow});

  // Gymnasium tilts the car by cos(3 x) rad, its stand-in for the slope's angle.
  const double tilt = std::cos(3 * position_);
  const Point car{position_, kClearance + height(position_)};
  scene.shapes.emplace_back(
      envs_detail::turned_box(car, tilt, -kCarHalfWidth, kCarHalfWidth, 0.0, kCarHeight, kBlack));
  for (const double wheel_x : {kCarHalfWidth / 2, -kCarHalfWidth / 2}) {
    scene.shapes.emplace_back(Circle{.centre = envs_detail::turned_point(car, tilt, wheel_x, 0.0),
                                     .radius = kCarHeight / 2.5,
                                     .fill = envs_detail::kGrey});
  }
  return scene;
}

Observation MountainCar::current_observation() const {
  return {static_cast<float>(position_), static_cast<float>(velocity_)};
}

std::unique_ptr<Env> envs_detail::make_mountain_car(const std::string& name,
                                                    const EnvOptions& options) {
  OptionReader reader(name, options);
  MountainCarConfig config;
  config.goal_velocity = reader.take_double("goal_velocity", 0.0);
  reader.finish();
  return std::make_unique<MountainCar>(config);
}

}  // namespace hdrl

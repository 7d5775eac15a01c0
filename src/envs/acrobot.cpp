#include "hdrl/envs/acrobot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "checks.hpp"
#include "factories.hpp"
#include "option_reader.hpp"
#include "scene_shapes.hpp"

namespace hdrl {
namespace {

constexpr const char* kName = "Acrobot-v1";
constexpr double kPi = std::numbers::pi;

constexpr double kDt = 0.2;
constexpr double kLinkLength1 = 1.0;
constexpr double kLinkMass1 = 1.0;
constexpr double kLinkMass2 = 1.0;
constexpr double kLinkComPos1 = 0.5;
constexpr double kLinkComPos2 = 0.5;
constexpr double kLinkMoi = 1.0;
constexpr double kMaxVel1 = 4 * kPi;
constexpr double kMaxVel2 = 9 * kPi;
constexpr double kAvailableTorque[] = {-1.0, 0.0, 1.0};
constexpr double kGravity = 9.8;

// [theta1, theta2, dtheta1, dtheta2, torque]: the torque rides along in the RK4 as Gymnasium's
// augmented state does, with derivative 0.
using Augmented = std::array<double, 5>;

// Python's x**2 on a float64 calls libm's pow(x, 2.0), which differs from x*x in the last bit
// for some x; this file is compiled with -fno-builtin-pow so that the call survives.
double square_pow(double x) { return std::pow(x, 2.0); }

// Gymnasium's _dsdt, each expression in Python's left-to-right order. cos(x - pi/2) stays a
// cosine: rewriting it as sin(x) changes the last bit.
Augmented derivative(const Augmented& y, AcrobotConfig::Dynamics dynamics) {
  const double m1 = kLinkMass1, m2 = kLinkMass2, l1 = kLinkLength1;
  const double lc1 = kLinkComPos1, lc2 = kLinkComPos2, i1 = kLinkMoi, i2 = kLinkMoi;
  const double g = kGravity;
  const double theta1 = y[0], theta2 = y[1], dtheta1 = y[2], dtheta2 = y[3], a = y[4];

  const double d1 = m1 * square_pow(lc1) +
                    m2 * (square_pow(l1) + square_pow(lc2) + 2 * l1 * lc2 * std::cos(theta2)) + i1 +
                    i2;
  const double d2 = m2 * (square_pow(lc2) + l1 * lc2 * std::cos(theta2)) + i2;
  const double phi2 = m2 * lc2 * g * std::cos(theta1 + theta2 - kPi / 2.0);
  const double phi1 = -m2 * l1 * lc2 * square_pow(dtheta2) * std::sin(theta2) -
                      2 * m2 * l1 * lc2 * dtheta2 * dtheta1 * std::sin(theta2) +
                      (m1 * lc1 + m2 * l1) * g * std::cos(theta1 - kPi / 2) + phi2;
  const double denominator = m2 * square_pow(lc2) + i2 - square_pow(d2) / d1;
  double ddtheta2 = 0.0;
  if (dynamics == AcrobotConfig::Dynamics::nips) {
    ddtheta2 = (a + d2 / d1 * phi1 - phi2) / denominator;
  } else {
    ddtheta2 =
        (a + d2 / d1 * phi1 - m2 * l1 * lc2 * square_pow(dtheta1) * std::sin(theta2) - phi2) /
        denominator;
  }
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  return {dtheta1, dtheta2, ddtheta1, ddtheta2, 0.0};
}

// y + scale * k, elementwise.
Augmented offset(const Augmented& y, double scale, const Augmented& k) {
  Augmented result{};
  for (std::size_t i = 0; i < y.size(); ++i) result[i] = y[i] + scale * k[i];
  return result;
}

// One classic RK4 step over [0, dt], summed as ((k1 + 2*k2) + 2*k3) + k4 and scaled by dt/6.
Augmented rk4(const Augmented& y0, AcrobotConfig::Dynamics dynamics) {
  const double h = kDt - 0.0;
  const double h2 = h / 2.0;
  const Augmented k1 = derivative(y0, dynamics);
  const Augmented k2 = derivative(offset(y0, h2, k1), dynamics);
  const Augmented k3 = derivative(offset(y0, h2, k2), dynamics);
  const Augmented k4 = derivative(offset(y0, h, k3), dynamics);
  Augmented y1{};
  for (std::size_t i = 0; i < y0.size(); ++i) {
    y1[i] = y0[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y1;
}

double wrap_angle(double x) {
  const double low = -kPi, high = kPi;
  const double diff = high - low;
  while (x > high) x = x - diff;
  while (x < low) x = x + diff;
  return x;
}

}  // namespace

Acrobot::Acrobot(AcrobotConfig config) : config_(config) {
  const std::vector<float> high{
      1.0F, 1.0F, 1.0F, 1.0F, static_cast<float>(kMaxVel1), static_cast<float>(kMaxVel2)};
  observation_space_.high = high;
  for (const float h : high) observation_space_.low.push_back(-h);
}

Observation Acrobot::reset(std::optional<std::uint64_t> seed) {
  Pcg64& rng = envs_detail::reset_generator(rng_, seed);
  // Gymnasium casts the drawn state to float32; it becomes float64 again at the first step.
  for (double& value : state_) value = static_cast<float>(rng.uniform(-0.1, 0.1));
  return current_observation();
}

StepResult Acrobot::step(int action) {
  envs_detail::check_action(action_space_, action, kName);
  const double torque = kAvailableTorque[action];
  const Augmented next =
      rk4({state_[0], state_[1], state_[2], state_[3], torque}, config_.dynamics);
  state_[0] = wrap_angle(next[0]);
  state_[1] = wrap_angle(next[1]);
  state_[2] = std::min(std::max(next[2], -kMaxVel1), kMaxVel1);
  state_[3] = std::min(std::max(next[3], -kMaxVel2), kMaxVel2);
  const bool terminated = -std::cos(state_[0]) - std::cos(state_[1] + state_[0]) > 1.0;
  const StepInfo info{.goal_reached = terminated};
  return {current_observation(), terminated ? 0.0 : -1.0, terminated, false, info};
}

std::vector<double> Acrobot::state() const { return {state_.begin(), state_.end()}; }

void Acrobot::set_state(std::span<const double> state) {
  envs_detail::check_state_size(state, state_.size(), kName);
  std::copy(state.begin(), state.end(), state_.begin());
}

Scene Acrobot::scene() const {
  constexpr double kLinkLength2 = 1.0;  // Gymnasium's LINK_LENGTH_2, which its dynamics never read
  constexpr double kBound = kLinkLength1 + kLinkLength2 + 0.2;
  constexpr double kMetresPerPixel = 2 * kBound / 500;  // Gymnasium's picture is 500 px wide
  constexpr double kLinkHalfWidth = 0.1;
  // Angles from straight down, counterclockwise: a link at angle a points along a - pi/2.
  const double angles[2] = {state_[0] - kPi / 2, state_[0] + state_[1] - kPi / 2};
  const double lengths[2] = {kLinkLength1, kLinkLength2};
  Scene scene{.left = -kBound, .right = kBound, .bottom = -kBound, .top = kBound};
  // The tip must rise above this line, one link length above the pivot.
  scene.shapes.emplace_back(Polyline{.points = {{-kBound, 1.0}, {kBound, 1.0}},
                                     .width = kMetresPerPixel,
                                     .colour = envs_detail::kBlack});
  Point joint{0.0, 0.0};
  for (int link = 0; link < 2; ++link) {
    scene.shapes.emplace_back(envs_detail::turned_box(joint, angles[link], 0.0, lengths[link],
                                                      -kLinkHalfWidth, kLinkHalfWidth,
                                                      Colour{0, 204, 204}));
    scene.shapes.emplace_back(
        Circle{.centre = joint, .radius = kLinkHalfWidth, .fill = envs_detail::kFlagYellow});
    joint = envs_detail::turned_point(joint, angles[link], lengths[link], 0.0);
  }
  return scene;
}

Observation Acrobot::current_observation() const {
  return {static_cast<float>(std::cos(state_[0])), static_cast<float>(std::sin(state_[0])),
          static_cast<float>(std::cos(state_[1])), static_cast<float>(std::sin(state_[1])),
          static_cast<float>(state_[2]),           static_cast<float>(state_[3])};
}

std::unique_ptr<Env> envs_detail::make_acrobot(const std::string& name, const EnvOptions& options) {
  OptionReader reader(name, options);
  AcrobotConfig config;
  if (const auto dynamics = reader.take("book_or_nips")) {
    if (*dynamics == "book") {
      config.dynamics = AcrobotConfig::Dynamics::book;
    } else if (*dynamics == "nips") {
      config.dynamics = AcrobotConfig::Dynamics::nips;
    } else {
      reader.reject("book_or_nips", *dynamics, "book or nips");
    }
  }
  reader.finish();
  return std::make_unique<Acrobot>(config);
}

}  // namespace hdrl

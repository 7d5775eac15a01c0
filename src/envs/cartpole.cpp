#include "hdrl/envs/cartpole.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "checks.hpp"
#include "factories.hpp"
#include "option_reader.hpp"
#include "scene_shapes.hpp"

namespace hdrl {
namespace {

constexpr const char* kName = "CartPole-v1";

// Gymnasium's constants. The derived ones are computed from the others, as Gymnasium does, so
// that they round the same way (0.1 + 1.0 is not the literal 1.1).
constexpr double kGravity = 9.8;
constexpr double kMassCart = 1.0;
constexpr double kMassPole = 0.1;
constexpr double kTotalMass = kMassPole + kMassCart;
constexpr double kLength = 0.5;
constexpr double kPoleMassLength = kMassPole * kLength;
constexpr double kForceMag = 10.0;
constexpr double kTau = 0.02;
constexpr double kThetaThreshold = 12 * 2 * std::numbers::pi / 360;
constexpr double kXThreshold = 2.4;

}  // namespace

CartPole::CartPole(CartPoleConfig config) : config_(config) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> high{static_cast<float>(kXThreshold * 2), inf,
                                static_cast<float>(kThetaThreshold * 2), inf};
  observation_space_.high = high;
  for (const float h : high) observation_space_.low.push_back(-h);
}

Observation CartPole::reset(std::optional<std::uint64_t> seed) {
  Pcg64& rng = envs_detail::reset_generator(rng_, seed);
  x_ = rng.uniform(-0.05, 0.05);
  x_dot_ = rng.uniform(-0.05, 0.05);
  theta_ = rng.uniform(-0.05, 0.05);
  theta_dot_ = rng.uniform(-0.05, 0.05);
  terminated_before_ = false;
  return current_observation();
}

StepResult CartPole::step(int action) {
  envs_detail::check_action(action_space_, action, kName);
  const double force = action == 1 ? kForceMag : -kForceMag;
  const double cos_theta = std::cos(theta_);
  const double sin_theta = std::sin(theta_);
  // Gymnasium's evaluation order, including three true divisions by the total mass.
  const double temp =
      (force + (kPoleMassLength * (theta_dot_ * theta_dot_)) * sin_theta) / kTotalMass;
  const double theta_acc =
      (kGravity * sin_theta - cos_theta * temp) /
      (kLength * (4.0 / 3.0 - (kMassPole * (cos_theta * cos_theta)) / kTotalMass));
  const double x_acc = temp - ((kPoleMassLength * theta_acc) * cos_theta) / kTotalMass;

  if (config_.integrator == CartPoleConfig::Integrator::euler) {
    // Positions advance with the velocities from before the step.
    x_ = x_ + kTau * x_dot_;
    x_dot_ = x_dot_ + kTau * x_acc;
    theta_ = theta_ + kTau * theta_dot_;
    theta_dot_ = theta_dot_ + kTau * theta_acc;
  } else {
    x_dot_ = x_dot_ + kTau * x_acc;
    x_ = x_ + kTau * x_dot_;
    theta_dot_ = theta_dot_ + kTau * theta_acc;
    theta_ = theta_ + kTau * theta_dot_;
  }

  // On the float64 state: the float32 observation would flip the outcome near the thresholds.
  const bool terminated = x_ < -kXThreshold || x_ > kXThreshold || theta_ < -kThetaThreshold ||
                          theta_ > kThetaThreshold;
  const bool sutton_barto = config_.sutton_barto_reward;
  double reward = 0.0;
  if (!terminated) {
    reward = sutton_barto ? 0.0 : 1.0;
  } else if (!terminated_before_) {
    terminated_before_ = true;
    reward = sutton_barto ? -1.0 : 1.0;
  } else {
    // Stepping on after the episode ended is undefined in Gymnasium; it pays this and goes on.
    reward = sutton_barto ? -1.0 : 0.0;
  }
  return {current_observation(), reward, terminated, false};
}

std::vector<double> CartPole::state() const { return {x_, x_dot_, theta_, theta_dot_}; }

void CartPole::set_state(std::span<const double> state) {
  envs_detail::check_state_size(state, 4, kName);
  x_ = state[0];
  x_dot_ = state[1];
  theta_ = state[2];
  theta_dot_ = state[3];
}

Scene CartPole::scene() const {
  // Gymnasium's sizes in its 600 px wide picture of the track, in metres.
  constexpr double kMetresPerPixel = 2 * kXThreshold / 600;
  constexpr double kTrackY = 100 * kMetresPerPixel;
  constexpr double kCartHalfWidth = 25 * kMetresPerPixel, kCartHalfHeight = 15 * kMetresPerPixel;
  constexpr double kAxleY = kTrackY + kCartHalfHeight / 2;
  constexpr double kPoleHalfWidth = 5 * kMetresPerPixel;
  constexpr double kPoleLength = 2 * kLength;
  using envs_detail::kBlack;
  Scene scene{
      .left = -kXThreshold, .right = kXThreshold, .bottom = 0.0, .top = 400 * kMetresPerPixel};
  scene.shapes.emplace_back(Polyline{.points = {{-kXThreshold, kTrackY}, {kXThreshold, kTrackY}},
                                     .width = kMetresPerPixel,
                                     .colour = kBlack});
  scene.shapes.emplace_back(envs_detail::rectangle(x_ - kCartHalfWidth, x_ + kCartHalfWidth,
                                                   kTrackY - kCartHalfHeight,
                                                   kTrackY + kCartHalfHeight, kBlack));
  // theta > 0 leans the pole toward +x: a clockwise turn.
  scene.shapes.emplace_back(envs_detail::turned_box(
      {x_, kAxleY}, -theta_, -kPoleHalfWidth, kPoleHalfWidth, -kPoleHalfWidth,
      kPoleLength - kPoleHalfWidth, Colour{202, 152, 101}));
  scene.shapes.emplace_back(
      Circle{.centre = {x_, kAxleY}, .radius = kPoleHalfWidth, .fill = Colour{129, 132, 203}});
  return scene;
}

Observation CartPole::current_observation() const {
  return {static_cast<float>(x_), static_cast<float>(x_dot_), static_cast<float>(theta_),
          static_cast<float>(theta_dot_)};
}

std::unique_ptr<Env> envs_detail::make_cartpole(const std::string& name,
                                                const EnvOptions& options) {
  OptionReader reader(name, options);
  CartPoleConfig config;
  config.sutton_barto_reward = reader.take_bool("sutton_barto_reward", false);
  if (const auto integrator = reader.take("kinematics_integrator")) {
    // Gymnasium selects semi-implicit Euler for any value but "euler"; an empty value is more
    // likely a mistake on the command line than a choice.
    if (integrator->empty()) {
      reader.reject("kinematics_integrator", *integrator, "euler or semi-implicit euler");
    }
    config.integrator = *integrator == "euler" ? CartPoleConfig::Integrator::euler
                                               : CartPoleConfig::Integrator::semi_implicit_euler;
  }
  reader.finish();
  return std::make_unique<CartPole>(config);
}

}  // namespace hdrl

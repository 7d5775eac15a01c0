#pragma once

// LunarLander's Box2D world: the moon, the lander and its two sprung legs, and the contact
// flags Gymnasium's contact listener keeps. Everything outside is float64; values become float
// only here, at the Box2D calls, as pybox2d converts them.

#include <box2d/box2d.h>

#include <array>
#include <vector>

#include "hdrl/scene.hpp"

namespace hdrl::envs_detail::lunar_lander {

// Gymnasium's constants; "px" are drawing units, divided by kScale to give metres.
constexpr double kFps = 50.0;
constexpr double kScale = 30.0;
constexpr double kViewportW = 600.0, kViewportH = 400.0;  // px
constexpr double kW = kViewportW / kScale;                // 20 m
constexpr double kH = kViewportH / kScale;                // 13.33 m
constexpr int kChunks = 11;
constexpr double kHelipadY = kH / 4;
constexpr double kLegAway = 20.0, kLegDown = 18.0;  // px

struct BodyState {
  double x = 0.0, y = 0.0;  // body origin (not the centre of mass), m
  double angle = 0.0;       // rad
  double vx = 0.0, vy = 0.0;
  double angular_velocity = 0.0;
};

class World {
 public:
  // terrain_y: the heights of the 11 terrain vertices at x = 0, 2, ..., 20 m.
  World(double gravity, const std::array<double, kChunks>& terrain_y);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  void apply_force_to_lander(double fx, double fy);
  void apply_torque_to_lander(double torque);
  void apply_impulse_to_lander(double ix, double iy, double point_x, double point_y);
  // One 1/50 s step with Gymnasium's 180 velocity and 60 position iterations.
  void step();

  BodyState lander() const;
  bool leg_contact(int leg) const { return contacts_.leg_contact[leg]; }
  // The lander's hull (not a leg) has touched the moon since the world was built.
  bool hull_touched_moon() const { return contacts_.hull_touched; }
  // False once Box2D has put the lander's island to sleep: the lander has come to rest.
  bool lander_awake() const { return lander_->IsAwake(); }
  // The polygons of the two legs and then of the hull, in metres, where the bodies are now:
  // Gymnasium draws them in this order.
  std::vector<std::vector<Point>> body_outlines() const;

 private:
  // Gymnasium's contact listener. The masks let only the hull and the legs touch the moon.
  struct Contacts final : b2ContactListener {
    void BeginContact(b2Contact* contact) override;
    void EndContact(b2Contact* contact) override;

    const b2Body* hull = nullptr;
    std::array<const b2Body*, 2> legs{};
    bool hull_touched = false;
    std::array<bool, 2> leg_contact{};
  };

  Contacts contacts_;  // declared before world_, so that it outlives the world as Box2D requires
  b2World world_;
  b2Body* lander_ = nullptr;
};

}  // namespace hdrl::envs_detail::lunar_lander

#include "lunar_lander_world.hpp"

namespace hdrl::envs_detail::lunar_lander {
namespace {

// Collision categories: the moon keeps Box2D's default 0x0001 and collides with everything;
// the lander and the legs collide with the moon only, never with each other.
constexpr uint16 kMoonCategory = 0x0001;
constexpr uint16 kHullCategory = 0x0010;
constexpr uint16 kLegCategory = 0x0020;

constexpr double kLanderPoly[][2] = {{-14, 17}, {-17, 0}, {-17, -10},
                                     {17, -10}, {17, 0},  {14, 17}};  // px
constexpr double kLegW = 2.0, kLegH = 8.0;                            // half-extents, px
constexpr double kLegSpringTorque = 40.0;

// px (as Gymnasium writes its constants) to metres, rounded to Box2D's float.
b2Vec2 metres(double x_px, double y_px) {
  return {static_cast<float>(x_px / kScale), static_cast<float>(y_px / kScale)};
}

b2Vec2 vec(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }

void add_moon(b2World& world, const std::array<double, kChunks>& terrain_y) {
  b2BodyDef def;  // static, at the origin
  b2Body* moon = world.CreateBody(&def);
  // The flat base edge under everything, with the default fixture (friction 0.2).
  b2EdgeShape base;
  base.SetTwoSided(vec(0, 0), vec(kW, 0));
  moon->CreateFixture(&base, 0.0F);
  for (int i = 0; i + 1 < kChunks; ++i) {
    const double x1 = kW / (kChunks - 1) * i;
    const double x2 = kW / (kChunks - 1) * (i + 1);
    b2EdgeShape edge;
    edge.SetTwoSided(vec(x1, terrain_y[i]), vec(x2, terrain_y[i + 1]));
    b2FixtureDef fixture;
    fixture.shape = &edge;
    fixture.density = 0.0F;
    fixture.friction = 0.1F;
    moon->CreateFixture(&fixture);
  }
}

b2Body* add_lander(b2World& world) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = vec(kW / 2, kH);
  def.angle = 0.0F;
  b2Body* lander = world.CreateBody(&def);

  b2Vec2 vertices[std::size(kLanderPoly)];
  for (std::size_t i = 0; i < std::size(kLanderPoly); ++i) {
    vertices[i] = metres(kLanderPoly[i][0], kLanderPoly[i][1]);
  }
  b2PolygonShape hull;
  hull.Set(vertices, static_cast<int32>(std::size(kLanderPoly)));
  b2FixtureDef fixture;
  fixture.shape = &hull;
  fixture.density = 5.0F;
  fixture.friction = 0.1F;
  fixture.restitution = 0.0F;
  fixture.filter.categoryBits = kHullCategory;
  fixture.filter.maskBits = kMoonCategory;
  lander->CreateFixture(&fixture);
  return lander;
}

// side = -1 builds Gymnasium's legs[0] (at +x), side = +1 its legs[1].
b2Body* add_leg(b2World& world, b2Body* lander, int side) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = vec(kW / 2 - side * kLegAway / kScale, kH);
  def.angle = static_cast<float>(side * 0.05);
  b2Body* leg = world.CreateBody(&def);

  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(kLegW / kScale), static_cast<float>(kLegH / kScale));
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = 1.0F;
  fixture.restitution = 0.0F;
  fixture.filter.categoryBits = kLegCategory;
  fixture.filter.maskBits = kMoonCategory;
  leg->CreateFixture(&fixture);

  // The fields are set directly, as Gymnasium does: Initialize() would set the reference angle
  // to the legs' starting +-0.05 rad where Gymnasium keeps 0, and the legs would hang differently.
  b2RevoluteJointDef joint;
  joint.bodyA = lander;
  joint.bodyB = leg;
  joint.localAnchorA = vec(0, 0);
  joint.localAnchorB = metres(side * kLegAway, kLegDown);
  joint.enableMotor = true;
  joint.enableLimit = true;
  joint.maxMotorTorque = static_cast<float>(kLegSpringTorque);
  joint.motorSpeed = static_cast<float>(0.3 * side);
  // The motor presses each leg against its outer limit; on touchdown the leg gives way toward the
  // inner one, a spring.
  if (side == -1) {
    joint.lowerAngle = static_cast<float>(0.9 - 0.5);
    joint.upperAngle = 0.9F;
  } else {
    joint.lowerAngle = -0.9F;
    joint.upperAngle = static_cast<float>(-0.9 + 0.5);
  }
  world.CreateJoint(&joint);
  return leg;
}

}  // namespace

World::World(double gravity, const std::array<double, kChunks>& terrain_y)
    : world_(vec(0, gravity)) {
  world_.SetContactListener(&contacts_);
  // Bodies in Gymnasium's order of creation: Box2D solves them in an order that follows it.
  add_moon(world_, terrain_y);
  lander_ = add_lander(world_);
  contacts_.hull = lander_;
  contacts_.legs[0] = add_leg(world_, lander_, -1);
  contacts_.legs[1] = add_leg(world_, lander_, +1);
}

void World::apply_force_to_lander(double fx, double fy) {
  lander_->ApplyForceToCenter(vec(fx, fy), true);
}

void World::apply_torque_to_lander(double torque) {
  lander_->ApplyTorque(static_cast<float>(torque), true);
}

void World::apply_impulse_to_lander(double ix, double iy, double point_x, double point_y) {
  lander_->ApplyLinearImpulse(vec(ix, iy), vec(point_x, point_y), true);
}

void World::step() {
  constexpr int32 kVelocityIterations = 6 * 30;
  constexpr int32 kPositionIterations = 2 * 30;
  world_.Step(static_cast<float>(1.0 / kFps), kVelocityIterations, kPositionIterations);
}

std::vector<std::vector<Point>> World::body_outlines() const {
  std::vector<std::vector<Point>> outlines;
  for (const b2Body* body : {contacts_.legs[0], contacts_.legs[1], contacts_.hull}) {
    for (const b2Fixture* fixture = body->GetFixtureList(); fixture; fixture = fixture->GetNext()) {
      const auto& polygon = *static_cast<const b2PolygonShape*>(fixture->GetShape());
      std::vector<Point>& outline = outlines.emplace_back();
      for (int32 i = 0; i < polygon.m_count; ++i) {
        const b2Vec2 vertex = body->GetWorldPoint(polygon.m_vertices[i]);
        outline.push_back({vertex.x, vertex.y});
      }
    }
  }
  return outlines;
}

BodyState World::lander() const {
  const b2Vec2& position = lander_->GetPosition();
  const b2Vec2& velocity = lander_->GetLinearVelocity();
  return {.x = position.x,
          .y = position.y,
          .angle = lander_->GetAngle(),
          .vx = velocity.x,
          .vy = velocity.y,
          .angular_velocity = lander_->GetAngularVelocity()};
}

void World::Contacts::BeginContact(b2Contact* contact) {
  const b2Body* a = contact->GetFixtureA()->GetBody();
  const b2Body* b = contact->GetFixtureB()->GetBody();
  if (a == hull || b == hull) hull_touched = true;
  for (std::size_t leg = 0; leg < legs.size(); ++leg) {
    if (a == legs[leg] || b == legs[leg]) leg_contact[leg] = true;
  }
}

void World::Contacts::EndContact(b2Contact* contact) {
  const b2Body* a = contact->GetFixtureA()->GetBody();
  const b2Body* b = contact->GetFixtureB()->GetBody();
  for (std::size_t leg = 0; leg < legs.size(); ++leg) {
    if (a == legs[leg] || b == legs[leg]) leg_contact[leg] = false;
  }
}

}  // namespace hdrl::envs_detail::lunar_lander

// What the environments' pictures show, as shapes: no renderer is involved.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "../support/error_of.hpp"
#include "../support/scripted_run.hpp"
#include "../support/test_names.hpp"
#include "hdrl/envs/cartpole.hpp"
#include "hdrl/envs/chain.hpp"
#include "hdrl/envs/deep_sea.hpp"
#include "hdrl/envs/lunar_lander.hpp"
#include "hdrl/envs/registry.hpp"

namespace hdrl {
namespace {

using testing::error_of;
using ::testing::HasSubstr;

template <class Shape>
std::vector<Shape> shapes_of(const Scene& scene) {
  std::vector<Shape> found;
  for (const auto& shape : scene.shapes) {
    if (const auto* one = std::get_if<Shape>(&shape)) found.push_back(*one);
  }
  return found;
}

Point centre_of(const Polygon& polygon) {
  Point sum;
  for (const Point& point : polygon.points) {
    sum.x += point.x / static_cast<double>(polygon.points.size());
    sum.y += point.y / static_cast<double>(polygon.points.size());
  }
  return sum;
}

bool every_point_is_finite(const Scene& scene) {
  const auto finite = [](const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  for (const auto& shape : scene.shapes) {
    const bool ok = std::visit(
        [&](const auto& one) {
          if constexpr (std::is_same_v<std::decay_t<decltype(one)>, Circle>) {
            return finite(one.centre) && one.radius > 0;
          } else {
            return std::ranges::all_of(one.points, finite) && !one.points.empty();
          }
        },
        shape);
    if (!ok) return false;
  }
  return true;
}

class EveryDrawableEnvironment : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDrawableEnvironment, OffersAFiniteSceneThroughItsWrappers) {
  const auto env = make_env(GetParam());
  env->reset(3);
  const Drawable* drawable = env->drawable();
  ASSERT_NE(drawable, nullptr);
  const Scene scene = drawable->scene();
  EXPECT_LT(scene.left, scene.right);
  EXPECT_LT(scene.bottom, scene.top);
  EXPECT_GE(scene.shapes.size(), 3U);
  EXPECT_TRUE(every_point_is_finite(scene));
  EXPECT_GT(drawable->frames_per_second(), 0.0);
}

TEST_P(EveryDrawableEnvironment, DrawsTheSameStateTheSameWayAndAStepChangesThePicture) {
  const auto env = make_env(GetParam());
  const auto again = make_env(GetParam());
  env->reset(3);
  again->reset(3);
  const Scene before = env->drawable()->scene();
  EXPECT_EQ(before, again->drawable()->scene());
  // Action 1 moves every one of these environments from its start.
  env->step(1);
  EXPECT_NE(env->drawable()->scene(), before);
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryDrawableEnvironment,
                         ::testing::Values("CartPole-v1", "CartPole-long", "Acrobot-v1",
                                           "Acrobot-sparse", "MountainCar-v0", "LunarLander-v3",
                                           "LunarLander-delayed", "Chain-10", "DeepSea-5"),
                         testing::CamelCaseName{});

TEST(EnvDrawable, IsNullForAnEnvironmentWithoutAPicture) {
  testing::ScriptedEnv env(3);
  EXPECT_EQ(env.drawable(), nullptr);
}

TEST(CartPoleScene, PutsTheCartAtItsPositionAndLeansThePoleWithTheAngle) {
  CartPole env;
  env.set_state(std::vector<double>{1.0, 0.0, 0.2, 0.0});
  const auto boxes = shapes_of<Polygon>(env.scene());
  ASSERT_EQ(boxes.size(), 2U);  // the cart, then the pole
  EXPECT_NEAR(centre_of(boxes[0]).x, 1.0, 1e-12);
  EXPECT_GT(centre_of(boxes[1]).x, 1.0) << "a positive angle leans the pole toward +x";
  EXPECT_GT(centre_of(boxes[1]).y, centre_of(boxes[0]).y) << "the pole stands on the cart";
}

TEST(CartPoleScene, ShowsTheWholeTrackBetweenTheThresholds) {
  const Scene scene = CartPole().scene();
  EXPECT_DOUBLE_EQ(scene.left, -2.4);
  EXPECT_DOUBLE_EQ(scene.right, 2.4);
}

TEST(AcrobotScene, HangsBothLinksStraightDownAtRest) {
  const auto env = make_env("Acrobot-v1");
  env->reset(0);
  env->restorable()->set_state(std::vector<double>{0.0, 0.0, 0.0, 0.0});
  const auto joints = shapes_of<Circle>(env->drawable()->scene());
  ASSERT_EQ(joints.size(), 2U);  // the pivot and the elbow
  EXPECT_NEAR(joints[0].centre.x, 0.0, 1e-12);
  EXPECT_NEAR(joints[0].centre.y, 0.0, 1e-12);
  EXPECT_NEAR(joints[1].centre.x, 0.0, 1e-12);
  EXPECT_NEAR(joints[1].centre.y, -1.0, 1e-12);
}

TEST(MountainCarScene, SetsTheCarOnTheHillAtItsPosition) {
  const auto env = make_env("MountainCar-v0");
  env->reset(0);
  env->restorable()->set_state(std::vector<double>{-0.5, 0.0});
  const auto polygons = shapes_of<Polygon>(env->drawable()->scene());
  ASSERT_EQ(polygons.size(), 2U);  // the flag, then the car
  const Point car = centre_of(polygons[1]);
  EXPECT_NEAR(car.x, -0.5, 0.02);
  EXPECT_GT(car.y, std::sin(3 * -0.5) * 0.45 + 0.55) << "above the hill's surface";
}

TEST(LunarLanderScene, IsAnErrorBeforeTheFirstReset) {
  const LunarLander env;
  EXPECT_THAT(error_of([&] { (void)env.scene(); }), HasSubstr("scene before the first reset"));
}

TEST(LunarLanderScene, ShowsTheTerrainOfItsResetAndTheBodiesWhereTheyAre) {
  LunarLander env;
  env.reset(5);
  const Scene scene = env.scene();
  const auto polygons = shapes_of<Polygon>(scene);
  ASSERT_GE(polygons.size(), 4U);
  // The sky lies above the terrain: its outline runs through the eleven terrain vertices.
  const Polygon& sky = polygons[0];
  ASSERT_EQ(sky.points.size(), 13U);
  for (std::size_t i = 0; i < 11; ++i) {
    EXPECT_DOUBLE_EQ(sky.points[i + 1].y, env.reset_draws().terrain_y[i]) << i;
  }
  // The legs and then the hull, outlined, the hull's centre near the body's origin.
  for (std::size_t body = 1; body <= 3; ++body) EXPECT_TRUE(polygons[body].outline) << body;
  const Point hull = centre_of(polygons[3]);
  const std::vector<double> state = env.state();
  EXPECT_NEAR(hull.x, state[0], 0.2);
  EXPECT_NEAR(hull.y, state[1], 0.2);
}

TEST(ChainScene, MarksTheAgentsStateAndBothPayingEnds) {
  Chain env(10);
  env.set_state(std::vector<double>{7.0});
  const auto circles = shapes_of<Circle>(env.scene());
  ASSERT_EQ(circles.size(), 11U);  // ten states and the agent
  EXPECT_DOUBLE_EQ(circles.back().centre.x, 7.0);
  EXPECT_NE(circles[0].fill, circles[1].fill) << "state 1 pays";
  EXPECT_NE(circles[9].fill, circles[1].fill) << "state N pays";
}

TEST(DeepSeaScene, DropsTheAgentBelowTheGridOnceTheEpisodeHasEnded) {
  DeepSea env(3);
  env.reset(0);
  for (int step = 0; step < 3; ++step) env.step(0);
  const auto polygons = shapes_of<Polygon>(env.scene());
  const Point agent = centre_of(polygons.back());
  EXPECT_LT(agent.y, 0.0);
  EXPECT_GT(agent.y, env.scene().bottom);
}

}  // namespace
}  // namespace hdrl

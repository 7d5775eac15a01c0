#include "hdrl/render/rasterise.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "../support/error_of.hpp"
#include "hdrl/envs/cartpole.hpp"
#include "image_bytes.hpp"

namespace hdrl {
namespace {

using testing::error_of;
using ::testing::HasSubstr;
using testing::pixel;

constexpr Colour kRed{255, 0, 0}, kGrey{90, 90, 90}, kWhite{255, 255, 255};

// The square [0, 10] x [0, 10] on grey.
Scene square_world(std::vector<Shape> shapes) {
  return {.left = 0,
          .right = 10,
          .bottom = 0,
          .top = 10,
          .background = kGrey,
          .shapes = std::move(shapes)};
}

TEST(Rasterise, PaintsTheBackgroundOfAnEmptySceneEverywhere) {
  const Image image = rasterise(square_world({}), 40, 30);
  ASSERT_EQ(image.width, 40);
  ASSERT_EQ(image.height, 30);
  ASSERT_EQ(image.rgb.size(), 40U * 30U * 3U);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) ASSERT_EQ(pixel(image, x, y), kGrey) << x << "," << y;
  }
}

TEST(Rasterise, PutsTheWorldsTopAtTheImagesTop) {
  const Scene scene =
      square_world({Polygon{.points = {{0, 5}, {10, 5}, {10, 10}, {0, 10}}, .fill = kRed}});
  const Image image = rasterise(scene, 50, 50);
  EXPECT_EQ(pixel(image, 25, 5), kRed) << "the upper half of the world";
  EXPECT_EQ(pixel(image, 25, 45), kGrey) << "the lower half";
}

TEST(Rasterise, KeepsTheWorldsAspectRatioAndCentresIt) {
  // A square world in a wide image: a circle filling it stays round, with margins beside it.
  const Scene scene = square_world({Circle{.centre = {5, 5}, .radius = 5, .fill = kRed}});
  const Image image = rasterise(scene, 200, 100);
  EXPECT_EQ(pixel(image, 100, 50), kRed);
  EXPECT_EQ(pixel(image, 100, 3), kRed) << "the circle reaches the top";
  EXPECT_EQ(pixel(image, 148, 50), kRed) << "and as far sideways, 50 px from the centre";
  EXPECT_EQ(pixel(image, 153, 50), kGrey) << "but no farther";
  EXPECT_EQ(pixel(image, 20, 50), kGrey) << "the margin";
}

TEST(Rasterise, DrawsAHairlineAtLeastOnePixelWide) {
  const Scene scene =
      square_world({Polyline{.points = {{0, 5}, {10, 5}}, .width = 1e-6, .colour = kWhite}});
  const Image image = rasterise(scene, 100, 100);
  int lit = 0;
  for (int y = 45; y < 55; ++y) lit += pixel(image, 50, y).r > kGrey.r ? 1 : 0;
  EXPECT_GE(lit, 1);
}

TEST(Rasterise, OutlinesAPolygonInItsOutlineColour) {
  const Scene scene = square_world({Polygon{
      .points = {{2, 2}, {8, 2}, {8, 8}, {2, 8}}, .fill = kRed, .outline = Colour{0, 0, 255}}});
  const Image image = rasterise(scene, 100, 100);
  EXPECT_EQ(pixel(image, 50, 50), kRed);
  EXPECT_GT(pixel(image, 50, 20).b, 100) << "the top edge, at y = 8";
}

TEST(Rasterise, GivesTheSameBytesForTheSameSceneAndSize) {
  CartPole env;
  env.reset(4);
  EXPECT_EQ(rasterise(env.scene(), 120, 80), rasterise(env.scene(), 120, 80));
}

TEST(Rasterise, DrawsTwoCartPoleStatesDifferentlyAndTwoEqualOnesAlike) {
  CartPole left, right, right_again;
  left.set_state(std::vector<double>{-1.0, 0.0, 0.05, 0.0});
  right.set_state(std::vector<double>{1.0, 0.0, -0.05, 0.0});
  right_again.set_state(std::vector<double>{1.0, 0.0, -0.05, 0.0});
  const Image a = rasterise(left.scene(), 150, 100);
  const Image b = rasterise(right.scene(), 150, 100);
  EXPECT_GT(testing::differing_pixels(a, b), 100U);
  EXPECT_EQ(testing::differing_pixels(b, rasterise(right_again.scene(), 150, 100)), 0U);
}

TEST(Rasterise, RefusesASizeOutsideItsRange) {
  EXPECT_THAT(error_of([] { rasterise(square_world({}), 0, 10); }),
              HasSubstr("1 to 8192 pixels wide and high, not 0x10"));
  EXPECT_THAT(error_of([] { rasterise(square_world({}), 10, kMaxImageSide + 1); }),
              HasSubstr("not 10x8193"));
}

TEST(Rasterise, RefusesASceneWithoutAnArea) {
  Scene flat = square_world({});
  flat.top = flat.bottom;
  EXPECT_THAT(error_of([&] { rasterise(flat, 10, 10); }), HasSubstr("an empty or infinite"));
  Scene endless = square_world({});
  endless.right = std::numeric_limits<double>::infinity();
  EXPECT_THAT(error_of([&] { rasterise(endless, 10, 10); }), HasSubstr("an empty or infinite"));
}

}  // namespace
}  // namespace hdrl

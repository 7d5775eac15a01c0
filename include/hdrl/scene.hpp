#pragma once

// What a picture of an environment shows, as plain shapes in the environment's own (world)
// coordinates, y pointing up. Environments describe their state this way and know nothing of
// pixels or of any drawing library; a renderer (hdrl/render) turns a Scene into an image.

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

namespace hdrl {

struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Colour&) const = default;
};

struct Point {
  double x = 0.0, y = 0.0;
  bool operator==(const Point&) const = default;
};

// A closed, filled polygon; the outline, if any, is a thin line along its edges.
struct Polygon {
  std::vector<Point> points{};
  Colour fill{};
  std::optional<Colour> outline{};
  bool operator==(const Polygon&) const = default;
};

struct Circle {
  Point centre{};
  double radius = 0.0;  // world units
  Colour fill{};
  bool operator==(const Circle&) const = default;
};

// An open line through the points. A renderer draws it at least one pixel wide, so that a
// thin line stays visible in a small image.
struct Polyline {
  std::vector<Point> points{};
  double width = 0.0;  // world units
  Colour colour{};
  bool operator==(const Polyline&) const = default;
};

using Shape = std::variant<Polygon, Circle, Polyline>;

struct Scene {
  // The rectangle of the world that the picture shows. A renderer keeps its aspect ratio (a
  // circle stays round) and centres it in an image of another shape, on the background.
  double left = 0.0, right = 1.0, bottom = 0.0, top = 1.0;
  Colour background{255, 255, 255};
  std::vector<Shape> shapes{};  // painted in this order, each over the ones before
  bool operator==(const Scene&) const = default;
};

}  // namespace hdrl

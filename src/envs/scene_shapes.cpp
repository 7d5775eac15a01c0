#include "scene_shapes.hpp"

#include <cmath>

namespace hdrl::envs_detail {

Point turned_point(Point origin, double angle, double x, double y) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {origin.x + c * x - s * y, origin.y + s * x + c * y};
}

Polygon turned_box(Point origin, double angle, double left, double right, double bottom, double top,
                   Colour fill) {
  return {
      .points = {turned_point(origin, angle, left, bottom),
                 turned_point(origin, angle, right, bottom),
                 turned_point(origin, angle, right, top), turned_point(origin, angle, left, top)},
      .fill = fill};
}

Polygon rectangle(double left, double right, double bottom, double top, Colour fill) {
  return turned_box({0.0, 0.0}, 0.0, left, right, bottom, top, fill);
}

}  // namespace hdrl::envs_detail

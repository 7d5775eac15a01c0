#include "hdrl/render/rasterise.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <variant>

#include "cairo_image.hpp"
#include "hdrl/error.hpp"

namespace hdrl {
namespace {

void set_colour(cairo_t* cr, Colour colour) {
  cairo_set_source_rgb(cr, colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
}

void trace(cairo_t* cr, const std::vector<Point>& points) {
  for (const Point& point : points) cairo_line_to(cr, point.x, point.y);
}

// Each shape in world units; `pixel` is one pixel's width in them.
struct ShapePainter {
  cairo_t* cr;
  double pixel;

  void operator()(const Polygon& polygon) const {
    trace(cr, polygon.points);
    cairo_close_path(cr);
    set_colour(cr, polygon.fill);
    if (!polygon.outline) {
      cairo_fill(cr);
      return;
    }
    cairo_fill_preserve(cr);
    set_colour(cr, *polygon.outline);
    cairo_set_line_width(cr, pixel);
    cairo_stroke(cr);
  }

  void operator()(const Circle& circle) const {
    cairo_new_sub_path(cr);
    cairo_arc(cr, circle.centre.x, circle.centre.y, circle.radius, 0.0, 2 * std::numbers::pi);
    set_colour(cr, circle.fill);
    cairo_fill(cr);
  }

  void operator()(const Polyline& line) const {
    trace(cr, line.points);
    set_colour(cr, line.colour);
    cairo_set_line_width(cr, std::max(line.width, pixel));
    cairo_stroke(cr);
  }
};

void check_size(int width, int height) {
  for (const int side : {width, height}) {
    if (side < 1 || side > kMaxImageSide) {
      throw Error(fmt::format("a picture is 1 to {} pixels wide and high, not {}x{}", kMaxImageSide,
                              width, height));
    }
  }
}

}  // namespace

Image rasterise(const Scene& scene, int width, int height) {
  check_size(width, height);
  const double world_width = scene.right - scene.left;
  const double world_height = scene.top - scene.bottom;
  if (!(std::isfinite(world_width) && std::isfinite(world_height) && world_width > 0 &&
        world_height > 0)) {
    throw Error(fmt::format("a scene shows an empty or infinite rectangle, x {} to {}, y {} to {}",
                            scene.left, scene.right, scene.bottom, scene.top));
  }
  const render_detail::CairoImage surface(width, height);
  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()),
                                                                   cairo_destroy);
  cairo_t* cr = context.get();
  set_colour(cr, scene.background);
  cairo_paint(cr);

  // World to pixels: one scale for both axes, the rectangle centred, y turned to point down.
  const double scale = std::min(width / world_width, height / world_height);
  const double margin_x = (width - scale * world_width) / 2;
  const double margin_y = (height - scale * world_height) / 2;
  cairo_translate(cr, margin_x - scale * scene.left, height - margin_y + scale * scene.bottom);
  cairo_scale(cr, scale, -scale);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const ShapePainter paint{cr, 1.0 / scale};
  for (const Shape& shape : scene.shapes) std::visit(paint, shape);

  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    throw Error(fmt::format("cairo could not draw the scene: {}",
                            cairo_status_to_string(cairo_status(cr))));
  }
  return surface.image();
}

}  // namespace hdrl

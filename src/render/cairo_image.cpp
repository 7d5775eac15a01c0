#include "cairo_image.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>

#include "hdrl/error.hpp"

namespace hdrl::render_detail {
namespace {

// CAIRO_FORMAT_RGB24 keeps a pixel as one native-endian 32-bit word, 0x00RRGGBB.
std::uint32_t* row(cairo_surface_t* surface, int y) {
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  return reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
}

}  // namespace

CairoImage::CairoImage(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height)) {
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    const char* why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    throw Error(fmt::format("cairo could not make a {}x{} picture: {}", width, height, why));
  }
}

CairoImage::CairoImage(const Image& image) : CairoImage(image.width, image.height) {
  if (image.rgb.size() !=
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3) {
    // No destroy here: the delegated constructor has finished, so the destructor runs.
    throw Error(fmt::format("a {}x{} picture needs {} bytes, this one has {}", image.width,
                            image.height, 3LL * image.width * image.height, image.rgb.size()));
  }
  cairo_surface_flush(surface_);
  const std::uint8_t* pixel = image.rgb.data();
  for (int y = 0; y < image.height; ++y) {
    std::uint32_t* out = row(surface_, y);
    for (int x = 0; x < image.width; ++x, pixel += 3) {
      out[x] = (std::uint32_t{pixel[0]} << 16) | (std::uint32_t{pixel[1]} << 8) | pixel[2];
    }
  }
  cairo_surface_mark_dirty(surface_);
}

CairoImage::~CairoImage() { cairo_surface_destroy(surface_); }

Image CairoImage::image() const {
  cairo_surface_flush(surface_);
  Image image{.width = cairo_image_surface_get_width(surface_),
              .height = cairo_image_surface_get_height(surface_)};
  image.rgb.reserve(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                    3);
  for (int y = 0; y < image.height; ++y) {
    const std::uint32_t* in = row(surface_, y);
    for (int x = 0; x < image.width; ++x) {
      image.rgb.push_back(static_cast<std::uint8_t>(in[x] >> 16));
      image.rgb.push_back(static_cast<std::uint8_t>(in[x] >> 8));
      image.rgb.push_back(static_cast<std::uint8_t>(in[x]));
    }
  }
  return image;
}

}  // namespace hdrl::render_detail

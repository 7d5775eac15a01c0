#pragma once

// A cairo image surface owned, and converted from and to an Image.

#include <cairo.h>

#include "hdrl/render/image.hpp"

namespace hdrl::render_detail {

class CairoImage {
 public:
  // A blank surface; throws hdrl::Error if cairo cannot make it.
  CairoImage(int width, int height);
  // A surface holding the image's pixels.
  explicit CairoImage(const Image& image);
  ~CairoImage();
  CairoImage(const CairoImage&) = delete;
  CairoImage& operator=(const CairoImage&) = delete;

  cairo_surface_t* get() const { return surface_; }
  // The pixels drawn so far.
  Image image() const;

 private:
  cairo_surface_t* surface_;
};

}  // namespace hdrl::render_detail

#pragma once

// Reading pixels of an Image, for the renderer's tests.

#include <cstddef>

#include "hdrl/render/image.hpp"
#include "hdrl/scene.hpp"

namespace hdrl::testing {

inline Colour pixel(const Image& image, int x, int y) {
  const std::size_t at =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + x) * 3;
  return {image.rgb[at], image.rgb[at + 1], image.rgb[at + 2]};
}

// How many pixels differ between two images of one size.
inline std::size_t differing_pixels(const Image& a, const Image& b) {
  std::size_t count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) count += pixel(a, x, y) == pixel(b, x, y) ? 0 : 1;
  }
  return count;
}

}  // namespace hdrl::testing

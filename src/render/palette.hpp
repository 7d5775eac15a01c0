#pragma once

// GIF's at most 256 colours for a rectangle of an image.

#include <cstdint>
#include <vector>

#include "hdrl/render/image.hpp"
#include "hdrl/scene.hpp"

namespace hdrl::render_detail {

struct Rectangle {
  int left = 0, top = 0, width = 0, height = 0;
};

struct IndexedPixels {
  std::vector<Colour> palette;          // at most 256
  std::vector<std::uint8_t> indices{};  // one per pixel of the rectangle, row by row
};

// The rectangle's own colours when it has at most 256, else its 256 most frequent ones (ties to
// the smaller 0xRRGGBB, so that the result never depends on hashing), every other pixel taking
// the nearest of them in RGB. Flat-shaded pictures keep their colours exactly; only some of the
// antialiased edges' blends move.
IndexedPixels index_colours(const Image& image, const Rectangle& area);

}  // namespace hdrl::render_detail

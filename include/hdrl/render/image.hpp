#pragma once

// A picture as plain bytes: what the renderer draws and what the PNG and GIF writers write.

#include <cstdint>
#include <vector>

namespace hdrl {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb{};  // row by row from the top, 3 bytes (red, green, blue) a pixel

  bool operator==(const Image&) const = default;
};

}  // namespace hdrl

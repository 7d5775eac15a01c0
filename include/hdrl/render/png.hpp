#pragma once

#include <filesystem>

#include "hdrl/render/image.hpp"

namespace hdrl {

// Writes the image as an 8-bit RGB PNG (cairo's writer). Throws hdrl::Error naming the file if
// it cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace hdrl

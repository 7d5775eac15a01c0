#pragma once

// A Scene drawn with cairo, antialiased: the same scene and size give the same bytes.

#include "hdrl/render/image.hpp"
#include "hdrl/scene.hpp"

namespace hdrl {

// The largest side rasterise accepts; far beyond any picture worth writing, and within GIF's
// 16-bit sizes.
inline constexpr int kMaxImageSide = 8192;

// The scene's world rectangle, scaled by one factor for both axes so that it fits, centred on the
// background. Throws hdrl::Error for a side outside 1..kMaxImageSide, a scene whose rectangle is
// empty or not finite, or a failure inside cairo.
Image rasterise(const Scene& scene, int width, int height);

}  // namespace hdrl

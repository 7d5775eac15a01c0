#include "palette.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <unordered_map>
#include <utility>

namespace hdrl::render_detail {
namespace {

constexpr std::size_t kMaxColours = 256;

using Packed = std::uint32_t;  // 0xRRGGBB

Packed pixel_at(const Image& image, int x, int y) {
  const std::size_t at =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + x) * 3;
  return (Packed{image.rgb[at]} << 16) | (Packed{image.rgb[at + 1]} << 8) | image.rgb[at + 2];
}

Colour unpacked(Packed packed) {
  return {static_cast<std::uint8_t>(packed >> 16), static_cast<std::uint8_t>(packed >> 8),
          static_cast<std::uint8_t>(packed)};
}

int distance(Colour a, Colour b) {
  const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return dr * dr + dg * dg + db * db;
}

std::uint8_t nearest(const std::vector<Colour>& palette, Colour colour) {
  std::size_t best = 0;
  int best_distance = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < palette.size(); ++i) {
    const int d = distance(palette[i], colour);
    if (d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  return static_cast<std::uint8_t>(best);
}

}  // namespace

IndexedPixels index_colours(const Image& image, const Rectangle& area) {
  std::unordered_map<Packed, std::size_t> counts;
  for (int y = area.top; y < area.top + area.height; ++y) {
    for (int x = area.left; x < area.left + area.width; ++x) ++counts[pixel_at(image, x, y)];
  }
  std::vector<std::pair<Packed, std::size_t>> by_count(counts.begin(), counts.end());
  std::sort(by_count.begin(), by_count.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  if (by_count.size() > kMaxColours) by_count.resize(kMaxColours);

  IndexedPixels indexed;
  std::unordered_map<Packed, std::uint8_t> index_of;
  for (const auto& [packed, count] : by_count) {
    index_of.emplace(packed, static_cast<std::uint8_t>(indexed.palette.size()));
    indexed.palette.push_back(unpacked(packed));
  }
  indexed.indices.reserve(static_cast<std::size_t>(area.width) *
                          static_cast<std::size_t>(area.height));
  for (int y = area.top; y < area.top + area.height; ++y) {
    for (int x = area.left; x < area.left + area.width; ++x) {
      const Packed packed = pixel_at(image, x, y);
      auto found = index_of.find(packed);
      if (found == index_of.end()) {
        found = index_of.emplace(packed, nearest(indexed.palette, unpacked(packed))).first;
      }
      indexed.indices.push_back(found->second);
    }
  }
  return indexed;
}

}  // namespace hdrl::render_detail

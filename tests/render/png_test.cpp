#include "hdrl/render/png.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "hdrl/render/rasterise.hpp"

namespace hdrl {
namespace {

using ::testing::HasSubstr;

class WritePng : public testing::ScratchDirectoryTest {};

std::uint32_t big_endian_at(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

TEST_F(WritePng, WritesAPngOfTheImagesSize) {
  const Scene scene{.shapes = {Circle{.centre = {0.5, 0.5}, .radius = 0.3, .fill = {200, 0, 0}}}};
  write_png(rasterise(scene, 64, 48), dir_ / "x.png");
  const std::string bytes = read(dir_ / "x.png");
  ASSERT_GT(bytes.size(), 33U);
  EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian_at(bytes, 16), 64U);
  EXPECT_EQ(big_endian_at(bytes, 20), 48U);
}

TEST_F(WritePng, NamesTheFileItCannotWrite) {
  const Image image = rasterise(Scene{}, 4, 4);
  EXPECT_THAT(testing::error_of([&] { write_png(image, dir_ / "no-such-dir" / "x.png"); }),
              HasSubstr("cannot write " + (dir_ / "no-such-dir" / "x.png").string()));
}

TEST_F(WritePng, RefusesAnImageWhoseBytesDoNotMatchItsSize) {
  const Image broken{.width = 4, .height = 4, .rgb = std::vector<std::uint8_t>(5)};
  EXPECT_THAT(testing::error_of([&] { write_png(broken, dir_ / "x.png"); }),
              HasSubstr("a 4x4 picture needs 48 bytes, this one has 5"));
}

}  // namespace
}  // namespace hdrl

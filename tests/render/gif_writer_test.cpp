#include "hdrl/render/gif_writer.hpp"

#include <gif_lib.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "../support/error_of.hpp"
#include "../support/scratch_directory.hpp"
#include "image_bytes.hpp"

namespace hdrl {
namespace {

using testing::error_of;
using ::testing::HasSubstr;
using testing::pixel;

constexpr Colour kBlue{20, 40, 200}, kYellow{220, 200, 10};

Image filled(int width, int height, Colour colour) {
  Image image{.width = width, .height = height};
  for (int i = 0; i < width * height; ++i)
    image.rgb.insert(image.rgb.end(), {colour.r, colour.g, colour.b});
  return image;
}

void set_pixel(Image& image, int x, int y, Colour colour) {
  const auto at = static_cast<std::size_t>((y * image.width + x) * 3);
  image.rgb[at] = colour.r;
  image.rgb[at + 1] = colour.g;
  image.rgb[at + 2] = colour.b;
}

// A GIF read back whole by giflib's decoder.
class DecodedGif {
 public:
  explicit DecodedGif(const std::filesystem::path& path) {
    int error = 0;
    gif_ = DGifOpenFileName(path.c_str(), &error);
    if (gif_ == nullptr || DGifSlurp(gif_) != GIF_OK) ADD_FAILURE() << "giflib cannot read it";
  }
  ~DecodedGif() {
    int error = 0;
    if (gif_) DGifCloseFile(gif_, &error);
  }
  DecodedGif(const DecodedGif&) = delete;
  DecodedGif& operator=(const DecodedGif&) = delete;

  const GifFileType& file() const { return *gif_; }
  int delay(int frame) const {
    GraphicsControlBlock control{};
    DGifSavedExtensionToGCB(gif_, frame, &control);
    return control.DelayTime;
  }
  // The picture shown at `frame`: each frame drawn over the ones before, as its disposal says.
  Image shown(int frame) const {
    Image canvas = filled(gif_->SWidth, gif_->SHeight, {0, 0, 0});
    for (int i = 0; i <= frame; ++i) {
      const SavedImage& image = gif_->SavedImages[i];
      const GifImageDesc& desc = image.ImageDesc;
      for (int y = 0; y < desc.Height; ++y) {
        for (int x = 0; x < desc.Width; ++x) {
          const GifColorType& c = desc.ColorMap->Colors[image.RasterBits[y * desc.Width + x]];
          set_pixel(canvas, desc.Left + x, desc.Top + y, {c.Red, c.Green, c.Blue});
        }
      }
    }
    return canvas;
  }

 private:
  GifFileType* gif_ = nullptr;
};

class GifFile : public testing::ScratchDirectoryTest {
 protected:
  std::filesystem::path path() const { return dir_ / "x.gif"; }
};

TEST_F(GifFile, IsAGif89aOfTheGivenSizeThatLoopsForever) {
  GifWriter gif(path(), 300, 200);
  gif.add_frame(filled(300, 200, kBlue), 4);
  gif.finish();
  const std::string bytes = read(path());
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_EQ(static_cast<unsigned char>(bytes[6]) | static_cast<unsigned char>(bytes[7]) << 8, 300);
  EXPECT_EQ(static_cast<unsigned char>(bytes[8]) | static_cast<unsigned char>(bytes[9]) << 8, 200);
  EXPECT_NE(bytes.find("NETSCAPE2.0\x03\x01\x00\x00", 0, 15), std::string::npos);
  EXPECT_EQ(bytes.back(), ';') << "the trailer";
}

TEST_F(GifFile, HoldsEveryFrameWithItsDelayAndShowsItsPixelsExactly) {
  Image first = filled(16, 12, kBlue);
  Image second = first;
  set_pixel(second, 3, 4, kYellow);
  Image third = second;
  set_pixel(third, 10, 9, kYellow);
  {
    GifWriter gif(path(), 16, 12);
    gif.add_frame(first, 2);
    gif.add_frame(second, 7);
    gif.add_frame(third, 100);
    EXPECT_EQ(gif.frames(), 3);
    gif.finish();
  }
  const DecodedGif decoded(path());
  ASSERT_EQ(decoded.file().ImageCount, 3);
  EXPECT_EQ(decoded.delay(0), 2);
  EXPECT_EQ(decoded.delay(1), 7);
  EXPECT_EQ(decoded.delay(2), 100);
  EXPECT_EQ(decoded.shown(0), first);
  EXPECT_EQ(decoded.shown(1), second);
  EXPECT_EQ(decoded.shown(2), third);
}

TEST_F(GifFile, StoresOnlyTheRectangleThatChangedAndOnePixelForAnUnchangedFrame) {
  const Image first = filled(20, 20, kBlue);
  Image second = first;
  set_pixel(second, 5, 6, kYellow);
  set_pixel(second, 7, 9, kYellow);
  {
    GifWriter gif(path(), 20, 20);
    gif.add_frame(first, 2);
    gif.add_frame(second, 2);
    gif.add_frame(second, 2);
    gif.finish();
  }
  const DecodedGif decoded(path());
  ASSERT_EQ(decoded.file().ImageCount, 3);
  const GifImageDesc& changed = decoded.file().SavedImages[1].ImageDesc;
  EXPECT_EQ(changed.Left, 5);
  EXPECT_EQ(changed.Top, 6);
  EXPECT_EQ(changed.Width, 3);
  EXPECT_EQ(changed.Height, 4);
  const GifImageDesc& unchanged = decoded.file().SavedImages[2].ImageDesc;
  EXPECT_EQ(unchanged.Width * unchanged.Height, 1);
  EXPECT_EQ(decoded.shown(2), second);
}

TEST_F(GifFile, KeepsAFramesCommonColoursExactWhenItHasMoreThan256) {
  // Two flat halves and 300 single pixels of colours of their own.
  Image frame = filled(40, 40, kBlue);
  for (int y = 20; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) set_pixel(frame, x, y, kYellow);
  }
  for (int i = 0; i < 300; ++i) {
    set_pixel(frame, i % 40, i / 40,
              {static_cast<std::uint8_t>(i % 256), 1, static_cast<std::uint8_t>(i / 256 + 2)});
  }
  {
    GifWriter gif(path(), 40, 40);
    gif.add_frame(frame, 2);
    gif.finish();
  }
  const Image shown = DecodedGif(path()).shown(0);
  EXPECT_EQ(pixel(shown, 20, 30), kYellow);
  EXPECT_EQ(pixel(shown, 39, 19), kBlue);
  EXPECT_GT(testing::differing_pixels(shown, frame), 0U) << "some of the 302 colours must merge";
  EXPECT_LT(testing::differing_pixels(shown, frame), 300U);
}

TEST_F(GifFile, RefusesAFrameOfAnotherSize) {
  GifWriter gif(path(), 10, 10);
  EXPECT_THAT(error_of([&] { gif.add_frame(filled(10, 11, kBlue), 2); }),
              HasSubstr("is 10x10, a frame of 10x11 does not fit"));
}

TEST_F(GifFile, NamesAFileItCannotCreate) {
  const auto missing = dir_ / "no-such-dir" / "x.gif";
  EXPECT_THAT(error_of([&] { GifWriter gif(missing, 10, 10); }),
              HasSubstr("cannot write " + missing.string()));
}

}  // namespace
}  // namespace hdrl

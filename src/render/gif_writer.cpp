#include "hdrl/render/gif_writer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <memory>

#include "hdrl/error.hpp"
#include "palette.hpp"

namespace hdrl {
namespace {

using render_detail::IndexedPixels;
using render_detail::Rectangle;

constexpr int kMaxGifSide = 65535;

bool same_pixel(const Image& a, const Image& b, int x, int y) {
  const auto at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + x) * 3;
  return std::memcmp(&a.rgb[at], &b.rgb[at], 3) == 0;
}

// The smallest rectangle holding every pixel that differs; one pixel if none does, since a
// frame must store at least that to carry its delay.
Rectangle changed_area(const Image& before, const Image& after) {
  int left = after.width, right = -1, top = after.height, bottom = -1;
  for (int y = 0; y < after.height; ++y) {
    for (int x = 0; x < after.width; ++x) {
      if (same_pixel(before, after, x, y)) continue;
      left = std::min(left, x);
      right = std::max(right, x);
      top = std::min(top, y);
      bottom = std::max(bottom, y);
    }
  }
  if (right < 0) return {0, 0, 1, 1};
  return {left, top, right - left + 1, bottom - top + 1};
}

// GIF's colour tables have 2, 4, ..., 256 entries; the unused ones stay black.
std::unique_ptr<ColorMapObject, decltype(&GifFreeMapObject)> colour_map(
    const std::vector<Colour>& palette) {
  int size = 2;
  while (size < static_cast<int>(palette.size())) size *= 2;
  std::array<GifColorType, 256> colours{};
  for (std::size_t i = 0; i < palette.size(); ++i) {
    colours[i] = {palette[i].r, palette[i].g, palette[i].b};
  }
  return {GifMakeMapObject(size, colours.data()), GifFreeMapObject};
}

}  // namespace

GifWriter::GifWriter(const std::filesystem::path& path, int width, int height)
    : path_(path), width_(width), height_(height) {
  if (width < 1 || width > kMaxGifSide || height < 1 || height > kMaxGifSide) {
    throw Error(fmt::format("a GIF is 1 to {} pixels wide and high, not {}x{}", kMaxGifSide, width,
                            height));
  }
  // Opened here rather than by EGifOpenFileName, which would make the file readable by its
  // owner alone: the umask decides, as for the PNG files beside it.
  const int descriptor = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (descriptor < 0) {
    throw Error(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
  }
  int error = 0;
  file_ = EGifOpenFileHandle(descriptor, &error);
  if (!file_) {
    ::close(descriptor);
    throw Error(fmt::format("cannot write {}: {}", path.string(), GifErrorString(error)));
  }
  // GIF89a, which delays and looping need; giflib would otherwise write GIF87a when streaming.
  EGifSetGifVersion(file_, true);
  // The Netscape extension's loop count 0: forever.
  const unsigned char loop_forever[3] = {1, 0, 0};
  const bool written = EGifPutScreenDesc(file_, width, height, 8, 0, nullptr) == GIF_OK &&
                       EGifPutExtensionLeader(file_, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
                       EGifPutExtensionBlock(file_, 11, "NETSCAPE2.0") == GIF_OK &&
                       EGifPutExtensionBlock(file_, 3, loop_forever) == GIF_OK &&
                       EGifPutExtensionTrailer(file_) == GIF_OK;
  if (!written) {
    const int why = file_->Error;
    EGifCloseFile(file_, &error);
    file_ = nullptr;
    throw Error(fmt::format("cannot write {}: {}", path.string(), GifErrorString(why)));
  }
}

GifWriter::~GifWriter() {
  if (file_) {
    int error = 0;
    EGifCloseFile(file_, &error);
  }
}

void GifWriter::add_frame(const Image& frame, int delay_centiseconds) {
  if (!file_) throw Error(fmt::format("{} is already complete", path_.string()));
  if (frame.width != width_ || frame.height != height_) {
    throw Error(fmt::format("{} is {}x{}, a frame of {}x{} does not fit", path_.string(), width_,
                            height_, frame.width, frame.height));
  }
  if (delay_centiseconds < 0 || delay_centiseconds > 65535) {
    throw Error(
        fmt::format("a GIF frame is shown 0 to 65535 centiseconds, not {}", delay_centiseconds));
  }
  const Rectangle area =
      previous_ ? changed_area(*previous_, frame) : Rectangle{0, 0, width_, height_};
  IndexedPixels pixels = render_detail::index_colours(frame, area);
  const auto map = colour_map(pixels.palette);

  // DISPOSE_DO_NOT: the next frame draws over this one, so only the change needs storing.
  const GraphicsControlBlock control{.DisposalMode = DISPOSE_DO_NOT,
                                     .UserInputFlag = false,
                                     .DelayTime = delay_centiseconds,
                                     .TransparentColor = NO_TRANSPARENT_COLOR};
  GifByteType extension[4];
  const auto extension_size = static_cast<int>(EGifGCBToExtension(&control, extension));
  bool written =
      map && EGifPutExtension(file_, GRAPHICS_EXT_FUNC_CODE, extension_size, extension) == GIF_OK &&
      EGifPutImageDesc(file_, area.left, area.top, area.width, area.height, false, map.get()) ==
          GIF_OK;
  for (int y = 0; written && y < area.height; ++y) {
    GifPixelType* line = pixels.indices.data() + static_cast<std::ptrdiff_t>(y) * area.width;
    written = EGifPutLine(file_, line, area.width) == GIF_OK;
  }
  if (!written) {
    throw Error(fmt::format("cannot write {}: {}", path_.string(), GifErrorString(file_->Error)));
  }
  previous_ = frame;
  ++frames_;
}

void GifWriter::finish() {
  if (!file_) return;
  int error = 0;
  const int closed = EGifCloseFile(file_, &error);
  file_ = nullptr;
  if (closed != GIF_OK) {
    throw Error(fmt::format("cannot complete {}: {}", path_.string(), GifErrorString(error)));
  }
}

}  // namespace hdrl

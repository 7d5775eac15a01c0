#pragma once

// An animated GIF written a frame at a time (giflib), so that an episode of any length never
// has to be held in memory. It loops forever, as an animation in a README should.

#include <filesystem>
#include <optional>

#include "hdrl/render/image.hpp"

struct GifFileType;  // giflib's, which only gif_writer.cpp includes

namespace hdrl {

class GifWriter {
 public:
  // Creates (or truncates) the file. Throws hdrl::Error naming it if it cannot be opened, or for
  // a side outside 1..65535.
  GifWriter(const std::filesystem::path& path, int width, int height);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // Shows `frame` for `delay_centiseconds` (GIF's unit). Each frame keeps its own 256 colours:
  // exactly the frame's own when it has no more, else its most frequent ones, every other
  // pixel taking the nearest of them. Only the rectangle that differs from the frame before is
  // stored. Throws hdrl::Error for a frame of another size, a delay outside 0..65535 or a
  // failed write.
  void add_frame(const Image& frame, int delay_centiseconds);
  // Completes the file; throws hdrl::Error if that fails. Without it the destructor closes a
  // file that may lack its end.
  void finish();

  long long frames() const { return frames_; }

 private:
  std::filesystem::path path_;
  int width_, height_;
  GifFileType* file_ = nullptr;  // null once closed
  std::optional<Image> previous_;
  long long frames_ = 0;
};

}  // namespace hdrl

#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace hdrl::cli {

ProgressLine::ProgressLine() : enabled_(isatty(STDOUT_FILENO) == 1) {}

void ProgressLine::show(const std::string& text, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && shown_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  shown_ = true;
  std::printf("\r\033[K%s", text.c_str());
  std::fflush(stdout);
}

void ProgressLine::print(const std::string& line) {
  if (enabled_ && shown_) std::printf("\r\033[K");
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  shown_ = false;
}

void ProgressLine::finish() {
  if (enabled_ && shown_) std::printf("\n");
  shown_ = false;
}

}  // namespace hdrl::cli

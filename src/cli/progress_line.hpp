#pragma once

// A live one-line progress display for long runs, shown only on a terminal so that logs and
// pipes get no noise. Redrawn at most ten times a second.

#include <chrono>
#include <string>

namespace hdrl::cli {

class ProgressLine {
 public:
  ProgressLine();  // enabled when stdout is a terminal
  void show(const std::string& text, bool force = false);
  void finish();  // leaves the last line standing and moves to the next
  // A line that stays, printed above the live one, on a terminal or not; the live line is
  // redrawn by the next show().
  void print(const std::string& line);

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace hdrl::cli

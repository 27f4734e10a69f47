#pragma once

// The progress line of `geoskel extract` on stderr: "geoskel: file.ply: sections 65%", redrawn
// in place. Only on a terminal (a pipe or a file gets nothing, so logs stay one line a run),
// only once a run has taken about a second (short runs stay silent), redrawn at most every
// 100 ms, and wiped before the summary line or an error is printed.

#include <chrono>
#include <string>
#include <string_view>

namespace geoskel::cli {

class ProgressLine {
 public:
  /// Draws nothing when `enabled` is false; otherwise only when stderr is a terminal.
  ProgressLine(std::string label, bool enabled);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Shows `stage` at `fraction` (0 to 1) of the run, within the throttle.
  void update(std::string_view stage, double fraction);
  /// Wipes the line, if one was drawn, so that the next line starts clean.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_draw_{};
};

}  // namespace geoskel::cli

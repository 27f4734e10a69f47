// The progress line: written with write(2) straight to stderr (fd 2), so that it never mixes
// with a half-flushed std::cerr line, and cleared with a carriage return and "erase line".
#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace geoskel::cli {
namespace {

constexpr auto kQuietStart = std::chrono::milliseconds(1000);
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

void write_stderr(const std::string& text) {
  // A progress line that cannot be written is no reason to fail the run.
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, text.data(), text.size());
}

}  // namespace

ProgressLine::ProgressLine(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled && ::isatty(STDERR_FILENO) == 1) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(std::string_view stage, double fraction) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now - start_ < kQuietStart) return;
  if (drawn_ && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  const int percent = static_cast<int>(100.0 * std::clamp(fraction, 0.0, 1.0));
  char line[64];
  std::snprintf(line, sizeof line, "%.*s %d%%",
                static_cast<int>(std::min<std::size_t>(stage.size(), 32)), stage.data(), percent);
  write_stderr("\r\033[Kgeoskel: " + label_ + ": " + line);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (!drawn_) return;
  write_stderr("\r\033[K");
  drawn_ = false;
}

}  // namespace geoskel::cli

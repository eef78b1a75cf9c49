#include "app/progress_line.h"

#include <cstdio>

#include "app/duration.h"

namespace sixbar::app {

ProgressLine::ProgressLine(std::string what, bool enabled)
    : what_(std::move(what)), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressLine::update(std::size_t done, std::size_t total) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool last = done >= total;
  if (!last && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
  std::string eta;
  if (!last && rate > 0) eta = " | ETA " + format_duration(static_cast<double>(total - done) / rate);
  std::fprintf(stderr, "\r%s: %zu / %zu (%.0f/s, %s)%s   ", what_.c_str(), done, total, rate,
               format_duration(seconds).c_str(), eta.c_str());
  if (last) {
    std::fprintf(stderr, "\n");
    finished_ = true;
  }
}

}  // namespace sixbar::app

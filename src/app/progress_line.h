#pragma once
// A progress line on stderr for a count of items: done / total, rate and ETA, redrawn in place.
#include <chrono>
#include <cstddef>
#include <string>

namespace sixbar::app {

class ProgressLine {
 public:
  explicit ProgressLine(std::string what, bool enabled = true);
  // Redraws at most a few times a second; the last call (done == total) ends the line.
  void update(std::size_t done, std::size_t total);

 private:
  std::string what_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
  bool finished_ = false;
};

}  // namespace sixbar::app

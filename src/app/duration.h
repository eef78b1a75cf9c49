#pragma once
// Durations on the command line: "90" or "90s" (seconds), "15m", "2h", "1h30m".
#include <string>

namespace sixbar::app {

// A budget shorter than this ends before the first path: refused as a mistake ("1e-300s").
inline constexpr double kMinimumDurationSeconds = 1;

// Throws io::InputError naming the flag when the text is not a duration (unsigned numbers with units
// s, m, h) of at least kMinimumDurationSeconds.
double parse_duration_seconds(const std::string& text, const std::string& flag);
std::string format_duration(double seconds);

}  // namespace sixbar::app

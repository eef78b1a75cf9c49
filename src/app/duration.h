#pragma once
// Durations on the command line: "90" or "90s" (seconds), "15m", "2h", "1h30m".
#include <string>

namespace sixbar::app {

// Throws io::InputError naming the flag when the text is not a positive duration.
double parse_duration_seconds(const std::string& text, const std::string& flag);
std::string format_duration(double seconds);

}  // namespace sixbar::app

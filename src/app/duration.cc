#include "app/duration.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "io/input_error.h"

namespace sixbar::app {

double parse_duration_seconds(const std::string& text, const std::string& flag) {
  double total = 0;
  std::size_t i = 0;
  bool any = false;
  while (i < text.size()) {
    std::size_t used = 0;
    double value;
    try {
      value = std::stod(text.substr(i), &used);
    } catch (const std::exception&) {
      throw io::InputError(flag + ": '" + text + "' is not a duration (examples: 90s, 15m, 2h)");
    }
    i += used;
    double unit = 1;
    if (i < text.size()) {
      char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
      if (c == 's' || c == 'm' || c == 'h') {
        unit = c == 'h' ? 3600 : c == 'm' ? 60 : 1;
        ++i;
      } else {
        throw io::InputError(flag + ": unknown unit in '" + text + "' (use s, m or h)");
      }
    }
    total += value * unit;
    any = true;
  }
  if (!any || !std::isfinite(total) || total <= 0)
    throw io::InputError(flag + ": '" + text + "' is not a positive duration");
  return total;
}

std::string format_duration(double seconds) {
  char buf[32];
  if (!std::isfinite(seconds)) return "?";
  if (seconds < 60) {
    std::snprintf(buf, sizeof buf, "%.1fs", seconds);
  } else if (seconds < 3600) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(seconds / 60), static_cast<int>(seconds) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(seconds / 3600), static_cast<int>(seconds / 60) % 60);
  }
  return buf;
}

}  // namespace sixbar::app

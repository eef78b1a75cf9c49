#include "app/duration.h"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "io/input_error.h"

namespace sixbar::app {

double parse_duration_seconds(const std::string& text, const std::string& flag) {
  // NUMBER[s|m|h] repeated ("1h30m", "90s", "2.5m"); a number is digits with an optional fraction and no
  // sign or exponent, so "5m-4m" and "1e-300s" are refused rather than read as 1 minute and 0 seconds.
  const std::string examples = " (examples: 90s, 15m, 1h30m)";
  double total = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t start = i;
    while (i < text.size() && (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
    const std::string number = text.substr(start, i - start);
    if (number.empty() || number == "." || number.find('.') != number.rfind('.'))
      throw io::InputError(flag + ": '" + text + "' is not a duration" + examples);
    double unit = 1;
    if (i < text.size()) {
      const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
      if (c != 's' && c != 'm' && c != 'h')
        throw io::InputError(flag + ": '" + text + "' is not a duration: unknown unit '" + text.substr(i, 1) +
                             "' (use s, m or h)" + examples);
      unit = c == 'h' ? 3600 : c == 'm' ? 60 : 1;
      ++i;
    }
    total += std::stod(number) * unit;
  }
  if (text.empty() || !std::isfinite(total))
    throw io::InputError(flag + ": '" + text + "' is not a duration" + examples);
  if (total < kMinimumDurationSeconds)
    throw io::InputError(flag + ": '" + text + "' is shorter than the shortest budget, 1s");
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

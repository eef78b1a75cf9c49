#include "app/flag_checks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "concurrency/thread_count.h"

namespace sixbar::app {
namespace {

// Parses all of `text` as a double; false for trailing characters or overflow.
bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

bool parse_unsigned(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

int available_cores() { return concurrency::available_cores(); }

CLI::Validator non_empty() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("an empty value") : std::string(); },
                        "NONEMPTY");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) {
        double v;
        if (!parse_double(s, v) || !std::isfinite(v)) return "'" + s + "' is not a finite number";
        return std::string();
      },
      "FINITE");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) {
        double v;
        if (!parse_double(s, v) || !std::isfinite(v)) return "'" + s + "' is not a finite number";
        if (!(v > 0)) return "'" + s + "' is not positive";
        return std::string();
      },
      "POSITIVE");
}

CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& s) {
        std::uint64_t v;
        if (!parse_unsigned(s, v))
          return "'" + s + "' is not an integer from 0 to 18446744073709551615 (2^64 - 1)";
        return std::string();
      },
      "UINT64");
}

int max_threads() { return std::max(kMinThreadCeiling, kThreadsPerCore * available_cores()); }

CLI::Validator thread_count() {
  return CLI::Validator(
      [](std::string& s) {
        std::uint64_t v;
        const std::uint64_t ceiling = static_cast<std::uint64_t>(max_threads());
        if (!parse_unsigned(s, v))
          return "'" + s + "' is not a thread count (0: all cores, else 1 to " + std::to_string(ceiling) + ")";
        if (v > ceiling)
          return s + " threads is more than " + std::to_string(ceiling) + ", the most allowed on the " +
                 std::to_string(available_cores()) + " cores of this machine (0 uses every core)";
        return std::string();
      },
      "THREADS");
}

}  // namespace sixbar::app

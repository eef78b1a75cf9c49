#pragma once
// Shared by the fuzz targets (docs/robustness.md, "Fuzz targets"): bad input must end in io::InputError;
// any other exception, a crash or a sanitizer report is a finding, so nothing else is caught here.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/input_error.h"

namespace sixbar::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `f`, accepting the one exception type of bad input.
template <class F>
void refused_or_read(F&& f) {
  try {
    f();
  } catch (const io::InputError&) {
  }
}

}  // namespace sixbar::fuzz

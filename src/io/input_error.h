#pragma once
// The one exception type for bad user input (files, flags, values). Numerical outcomes are not
// exceptions: they are result codes in the library that produced them (docs/equations.md §8).
#include <stdexcept>
#include <string>

namespace sixbar::io {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace sixbar::io

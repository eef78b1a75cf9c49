// Fuzz target: functions files (`sixbar fit`'s functions.json), read and evaluated over a crank turn as
// `sixbar analyze --functions` does. Every value of an accepted file must be finite.
#include <cmath>
#include <cstdlib>

#include "fuzz_support.h"
#include "io/functions_file.h"
#include "io/json_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixbar::fuzz::refused_or_read([&] {
    const auto json = sixbar::io::parse_json_text(sixbar::fuzz::as_text(data, size), "fuzz.json");
    const sixbar::trajectory::JointFunctions functions = sixbar::io::parse_functions(json, "fuzz.json");
    for (sixbar::trajectory::Joint j : sixbar::trajectory::kJoints)
      for (int k = 0; k < 16; ++k)
        if (!std::isfinite(functions[j].value(0.4 * k))) std::abort();  // accepted, yet not finite
  });
  return 0;
}

// Fuzz target: Bertini input files, parsed and compiled into a PolynomialSystem (expansion, degrees,
// straight-line programs), as `sixbar solve-system` does before it tracks.
#include "fuzz_support.h"
#include "homotopy/bertini_parser.h"
#include "homotopy/polynomial_system.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixbar::fuzz::refused_or_read([&] {
    sixbar::homotopy::ParsedSystem parsed = sixbar::homotopy::parse_bertini(sixbar::fuzz::as_text(data, size), "fuzz.input");
    if (parsed.variables.size() > 8) return;  // solve-system's own limit is 100; small keeps each run fast
    sixbar::homotopy::PolynomialSystem system(std::move(parsed));
    (void)system.degrees();
  });
  return 0;
}

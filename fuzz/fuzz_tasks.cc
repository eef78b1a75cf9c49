// Fuzz target: task files ({"phi": [...], "psi": [...]}, 11 positions), as `sixbar synthesize` and
// `sixbar analyze --tasks` read them.
#include "fuzz_support.h"
#include "io/json_file.h"
#include "io/linkage_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixbar::fuzz::refused_or_read([&] {
    const auto json = sixbar::io::parse_json_text(sixbar::fuzz::as_text(data, size), "fuzz.json");
    (void)sixbar::io::parse_tasks(json, "fuzz.json");
  });
  return 0;
}

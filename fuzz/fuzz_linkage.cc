// Fuzz target: linkage files ({"C": [re, im], ..., "H": [re, im]}), read and checked for degeneracy as
// `sixbar analyze` does before the analysis.
#include "fuzz_support.h"
#include "io/json_file.h"
#include "io/linkage_file.h"
#include "mechanism/linkage.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixbar::fuzz::refused_or_read([&] {
    const auto json = sixbar::io::parse_json_text(sixbar::fuzz::as_text(data, size), "fuzz.json");
    const sixbar::io::LinkageJoints j = sixbar::io::parse_linkage(json, "fuzz.json");
    (void)sixbar::mechanism::degeneracy(sixbar::mechanism::Linkage{j.C, j.D, j.F, j.G, j.H});
  });
  return 0;
}

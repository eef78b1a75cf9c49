// Fuzz target: motion files (docs/motion-file.md), read and fitted as `sixbar fit` does.
#include "fuzz_support.h"
#include "io/json_file.h"
#include "io/motion_file.h"
#include "trajectory/joint_function_fit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sixbar::fuzz::refused_or_read([&] {
    const auto json = sixbar::io::parse_json_text(sixbar::fuzz::as_text(data, size), "fuzz.json");
    const sixbar::trajectory::Motion motion = sixbar::io::parse_motion(json, "fuzz.json");
    if (motion.wrist.size() > 64) return;  // the fit's cost grows with the points; the reader is what is fuzzed
    const auto fit = sixbar::trajectory::fit_joint_functions(motion);
    sixbar::io::throw_if_failed(fit, motion, "fuzz.json");
  });
  return 0;
}

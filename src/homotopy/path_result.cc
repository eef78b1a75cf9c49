#include "homotopy/path_result.h"

namespace sixbar::homotopy {

bool is_success(PathCode code) { return code == PathCode::success; }

bool is_failure(PathCode code) {
  return code == PathCode::step_too_small || code == PathCode::too_many_steps || code == PathCode::newton_failed;
}

const char* to_string(PathCode code) {
  switch (code) {
    case PathCode::success: return "success";
    case PathCode::at_infinity: return "at_infinity";
    case PathCode::singular: return "singular";
    case PathCode::step_too_small: return "step_too_small";
    case PathCode::too_many_steps: return "too_many_steps";
    case PathCode::newton_failed: return "newton_failed";
  }
  return "unknown";
}

}  // namespace sixbar::homotopy

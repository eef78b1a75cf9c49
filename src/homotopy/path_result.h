#pragma once
// The outcome of tracking one path: a result code instead of an exception (docs/equations.md §7), the endpoint,
// and the numbers the endgame and the final Newton refinement measured.
#include <complex>
#include <vector>

namespace sixbar::homotopy {

using Complex = std::complex<double>;

enum class PathCode {
  success,         // finite, nonsingular endpoint; Newton refinement converged quadratically
  at_infinity,     // the path diverges (stable negative valuation or huge norm)
  singular,        // finite endpoint with a singular Jacobian (cycle number > 1 or Newton not quadratic)
  step_too_small,  // tracking failed: the step size fell below the minimum
  too_many_steps,  // tracking failed: step budget spent
  newton_failed    // tracking failed: the corrector could not start (singular or non-finite Jacobian)
};

// True for PathCode::success.
bool is_success(PathCode code);
// True for the three tracking failures (neither classified finite, singular nor at infinity).
bool is_failure(PathCode code);
const char* to_string(PathCode code);

struct PathResult {
  PathCode code = PathCode::newton_failed;
  std::vector<Complex> x;  // the endpoint (or the last point reached, for failures)
  Complex t = 0.0;         // where x lies on the path (t_end unless tracking failed)
  int steps = 0, rejected_steps = 0;
  double residual = 0;   // max_i |H_i(x, t)| after refinement
  double condition = 0;  // 1-norm condition number of dH/dx at the endpoint
  int cycle_number = 1;  // winding number found by the Cauchy endgame (1 for smooth endpoints)
  bool used_double_double = false;  // the path was (re)tracked in double-double
};

}  // namespace sixbar::homotopy

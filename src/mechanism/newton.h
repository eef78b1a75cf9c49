#pragma once
// Newton's method for a homotopy::System at fixed parameters: refines a point near a nonsingular solution
// (planted-solution checks, endpoint polishing). A result code, not an exception, says how it ended.
#include <vector>

#include "homotopy/system.h"

namespace sixbar::mechanism {

enum class NewtonCode { converged, singular_jacobian, max_iterations };

struct NewtonOptions {
  int max_iterations = 20;
  // Converged when |dx| <= step_tolerance * (1 + |x|) (max norms), or when |dx| stops halving while below
  // sqrt(step_tolerance) * (1 + |x|): the precision floor of an ill-conditioned solution.
  double step_tolerance = 1e-13;
};

struct NewtonResult {
  NewtonCode code = NewtonCode::max_iterations;
  int iterations = 0;
  double last_step = 0;  // max norm of the last correction
};

// Refines x (system.num_variables() values) in place for parameters p.
NewtonResult newton_refine(const homotopy::System& system, const homotopy::Complex* p, homotopy::Complex* x,
                           const NewtonOptions& options = {});
// The same in double-double (use step_tolerance about 1e-28): refines ill-conditioned solutions, such as
// real tasks with condition numbers up to 1e11, to full double accuracy.
NewtonResult newton_refine(const homotopy::System& system, const homotopy::ComplexDD* p,
                           homotopy::ComplexDD* x, const NewtonOptions& options);

}  // namespace sixbar::mechanism

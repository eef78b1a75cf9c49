#pragma once
// A smooth target function through 11 task positions equally spaced in phi (phi_j = 2 pi j / 11): the
// trigonometric interpolant of degree 5, after the output's net turns n phi are taken out. It serves as
// the target joint function of planted tasks in tests and benchmarks (cheap to evaluate, exact at the
// task positions, close to the planted linkage's own motion between them).
#include "mechanism/function_analysis.h"
#include "mechanism/task_positions.h"

namespace sixbar::mechanism {

// f with f(phi_j) = psi_j (mod 2 pi) for tasks at phi_j = 2 pi j / 11; phi_start = 0.
TargetFunction trigonometric_target(const TaskPositions& tasks);

}  // namespace sixbar::mechanism

#include "homotopy/homotopy.h"

namespace sixbar::homotopy {

std::unique_ptr<LinearSolver> Homotopy::make_linear_solver() const {
  return std::make_unique<DenseLU<Complex>>(num_variables());
}

std::unique_ptr<LinearSolverDD> Homotopy::make_linear_solver_dd() const {
  return std::make_unique<DenseLU<ComplexDD>>(num_variables());
}

}  // namespace sixbar::homotopy

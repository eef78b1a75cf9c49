#include "homotopy/homotopy.h"

#include <cstddef>
#include <vector>

namespace sixbar::homotopy {

std::unique_ptr<LinearSolver> Homotopy::make_linear_solver() const {
  return std::make_unique<DenseLU<Complex>>(num_variables());
}

std::unique_ptr<LinearSolverDD> Homotopy::make_linear_solver_dd() const {
  return std::make_unique<DenseLU<ComplexDD>>(num_variables());
}

void Homotopy::evaluate_lanes(const ComplexLanes<4>* x, const ComplexLanes<4>& t, ComplexLanes<4>* h,
                              ComplexLanes<4>* hx, ComplexLanes<4>* ht) const {
  const std::size_t n = static_cast<std::size_t>(num_variables());
  thread_local std::vector<Complex> scratch;  // evaluate must not allocate after warm-up
  if (scratch.size() < n * (n + 3)) scratch.resize(n * (n + 3));
  Complex *xl = scratch.data(), *hl = xl + n, *htl = hl + n, *hxl = htl + n;
  for (int lane = 0; lane < 4; ++lane) {
    for (std::size_t k = 0; k < n; ++k) xl[k] = x[k].lane(lane);
    evaluate(xl, t.lane(lane), hl, hx ? hxl : nullptr, ht ? htl : nullptr);
    for (std::size_t i = 0; i < n; ++i) {
      h[i].set_lane(lane, hl[i]);
      if (ht) ht[i].set_lane(lane, htl[i]);
    }
    if (hx)
      for (std::size_t k = 0; k < n * n; ++k) hx[k].set_lane(lane, hxl[k]);
  }
}

}  // namespace sixbar::homotopy

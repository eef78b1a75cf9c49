#include "synthesis/cognate_choice.h"

#include <algorithm>

#include "concurrency/parallel_for.h"
#include "concurrency/thread_count.h"
#include "homotopy/linear_solver.h"
#include "mechanism/symmetry.h"

namespace sixbar::synthesis {
namespace {

using homotopy::Complex;

// The workspace of condition numbers of n unknowns; one per thread.
struct ConditionScratch {
  explicit ConditionScratch(int size) : lu(size), h(size), hx(size * size), column(size) {}
  double measure(const homotopy::Homotopy& homotopy, const Complex* x, Complex t) {
    homotopy.evaluate(x, t, h.data(), hx.data(), nullptr);
    return homotopy::condition_number(lu, hx.data(), column.data());
  }
  homotopy::DenseLU<Complex> lu;
  std::vector<Complex> h, hx, column;
};

}  // namespace

double condition_number(const homotopy::Homotopy& h, const Complex* x, Complex t) {
  ConditionScratch scratch(h.num_variables());
  return scratch.measure(h, x, t);
}

void choose_best_conditioned_cognates(const homotopy::Homotopy& h, Complex t, std::vector<Complex>& points,
                                      const std::vector<std::size_t>& which, int threads) {
  // Three LUs and thirty solves a point: a few hundred points a chunk; each point is its own.
  concurrency::parallel_for(which.size(), concurrency::resolve_threads(threads), 256, [&](std::size_t first, std::size_t last) {
    const mechanism::StephensonGroupAction group;
    ConditionScratch scratch(mechanism::kNumUnknowns);
    std::vector<Complex> orbit(mechanism::kOrbitValues);
    for (std::size_t j = first; j < last; ++j) {
      Complex* x = points.data() + mechanism::kNumUnknowns * which[j];
      if (!group.orbit(x, orbit.data())) continue;
      int best = 0;
      double best_condition = scratch.measure(h, orbit.data(), t);
      for (int k = 1; k < 3; ++k) {
        const double c = scratch.measure(h, orbit.data() + mechanism::kNumUnknowns * k, t);
        if (c < best_condition) best = k, best_condition = c;
      }
      if (best != 0) std::copy_n(orbit.begin() + mechanism::kNumUnknowns * best, mechanism::kNumUnknowns, x);
    }
  });
}

}  // namespace sixbar::synthesis

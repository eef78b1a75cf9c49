#include "mechanism/stephenson_lanes.h"

#include <algorithm>

#include "mechanism/stephenson_equations.h"
#include "mechanism/synthesis_system.h"

namespace sixbar::mechanism {
namespace {

using Complex = std::complex<double>;

// Lanes 0..count-1 of v as consecutive numbers at out.
template <class L, class S>
void store_lanes(const L& v, int count, S* out) {
  for (int lane = 0; lane < count; ++lane) out[lane] = v.lane(lane);
}

template <class L>
L broadcast(const std::complex<double>& x) {
  return L(x);
}
template <class L>
L broadcast(const homotopy::ComplexDD& x) {
  return homotopy::make_lanes(x, x, x, x);
}

template <class S, class Groups>
void evaluate_lanes(const S* x, const Groups& groups, S* f, S* jx, S* fdp) {
  constexpr int n = 10;
  for_each_group(groups, [&](const auto& P, int first) {
    using L = std::decay_t<decltype(P.Q)>;
    L xl[n], dx[n], dp[4];
    for (int k = 0; k < n; ++k) xl[k] = broadcast<L>(x[k]);
    const L e = stephenson_equation(xl, P.Q, P.S, P.Qb, P.Sb, jx ? dx : nullptr, fdp ? dp : nullptr);
    const int count = std::min(L::kWidth, kPositions - first);
    store_lanes(e, count, f + first);
    if (jx)
      for (int k = 0; k < n; ++k) store_lanes(dx[k], count, jx + first + n * k);
    if (fdp) store_lanes(dp[0] * P.dQ + dp[1] * P.dS + dp[2] * P.dQb + dp[3] * P.dSb, count, fdp + first);
  });
}

}  // namespace

void evaluate_stephenson_lanes(const Complex* x, const PositionGroups& groups, Complex* f, Complex* jx, Complex* fdp) {
  evaluate_lanes(x, groups, f, jx, fdp);
}

void evaluate_stephenson_lanes(const homotopy::ComplexDD* x, const PositionGroupsDD& groups, homotopy::ComplexDD* f,
                               homotopy::ComplexDD* jx, homotopy::ComplexDD* fdp) {
  evaluate_lanes(x, groups, f, jx, fdp);
}

}  // namespace sixbar::mechanism

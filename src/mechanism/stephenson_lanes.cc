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
  constexpr int n = kNumUnknowns;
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

void evaluate_stephenson_pairs(const homotopy::ComplexLanes<4>* x, const PairLanes* groups,
                               homotopy::ComplexLanes<4>* f, homotopy::ComplexLanes<4>* jx,
                               homotopy::ComplexLanes<4>* fdp) {
  static_assert(2 * kPairGroups == kPositions);
  using L = homotopy::ComplexLanes<8>;
  constexpr int n = kNumUnknowns;
  L xl[n], dx[n], dp[4];
  for (int k = 0; k < n; ++k) xl[k] = join_lanes(x[k], x[k]);
  for (int g = 0; g < kPairGroups; ++g) {
    const PairLanes& P = groups[g];
    const L e = stephenson_equation(xl, P.Q, P.S, P.Qb, P.Sb, jx ? dx : nullptr, fdp ? dp : nullptr);
    const int i = 2 * g;
    f[i] = low_half(e);
    f[i + 1] = high_half(e);
    if (jx)
      for (int k = 0; k < n; ++k) {
        jx[i + n * k] = low_half(dx[k]);
        jx[i + 1 + n * k] = high_half(dx[k]);
      }
    if (fdp) {
      const L v = dp[0] * P.dQ + dp[1] * P.dS + dp[2] * P.dQb + dp[3] * P.dSb;
      fdp[i] = low_half(v);
      fdp[i + 1] = high_half(v);
    }
  }
}

}  // namespace sixbar::mechanism

#include "mechanism/synthesis_system.h"

#include <algorithm>
#include <cmath>

#include "mechanism/stephenson_lanes.h"
#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

namespace {

template <class T>
void evaluate_system(const T* x, const T* p, T* f, T* jx, T* jp) {
  constexpr int n = kNumUnknowns;
  if (jp) std::fill(jp, jp + n * kNumParameters, T(0.0));
  T dx[n], dp[4];
  for (int j = 1; j <= kPositions; ++j) {
    const int i = j - 1;  // equation row
    f[i] = stephenson_equation(x, p[index_Q(j)], p[index_S(j)], p[index_Qb(j)], p[index_Sb(j)],
                               jx ? dx : nullptr, jp ? dp : nullptr);
    if (jx)
      for (int k = 0; k < n; ++k) jx[i + n * k] = dx[k];
    if (jp) {
      jp[i + n * index_Q(j)] = dp[0];
      jp[i + n * index_S(j)] = dp[1];
      jp[i + n * index_Qb(j)] = dp[2];
      jp[i + n * index_Sb(j)] = dp[3];
    }
  }
}

// The 40 parameters (and a direction, when v is not null) into the lanes of the groups, in double
// or double-double.
template <class S, class Groups>
void parameter_lanes(const S* p, const S* v, Groups& groups) {
  constexpr int last = kPositions - 1;
  for_each_group(groups, [&](auto& P, int k) {
    using L = std::decay_t<decltype(P.Q)>;
    P.Q = load_lanes<L>(p + index_Q(1), k, last);
    P.S = load_lanes<L>(p + index_S(1), k, last);
    P.Qb = load_lanes<L>(p + index_Qb(1), k, last);
    P.Sb = load_lanes<L>(p + index_Sb(1), k, last);
    if (v) {
      P.dQ = load_lanes<L>(v + index_Q(1), k, last);
      P.dS = load_lanes<L>(v + index_S(1), k, last);
      P.dQb = load_lanes<L>(v + index_Qb(1), k, last);
      P.dSb = load_lanes<L>(v + index_Sb(1), k, last);
    }
  });
}

}  // namespace

void SynthesisSystem::evaluate_directional(const Complex* x, const Complex* p, const Complex* dp, Complex* f,
                                           Complex* jx, Complex* fdp) const {
  PositionGroups groups;
  parameter_lanes(p, fdp ? dp : nullptr, groups);
  evaluate_stephenson_lanes(x, groups, f, jx, fdp);
}

void SynthesisSystem::evaluate_directional(const homotopy::ComplexDD* x, const homotopy::ComplexDD* p,
                                           const homotopy::ComplexDD* dp, homotopy::ComplexDD* f,
                                           homotopy::ComplexDD* jx, homotopy::ComplexDD* fdp) const {
  PositionGroupsDD groups;
  parameter_lanes(p, fdp ? dp : nullptr, groups);
  evaluate_stephenson_lanes(x, groups, f, jx, fdp);
}

void SynthesisSystem::evaluate_on_line(const homotopy::ComplexLanes<4>* x, const Complex* a, const Complex* d,
                                       const homotopy::ComplexLanes<4>& tau, homotopy::ComplexLanes<4>* f,
                                       homotopy::ComplexLanes<4>* jx, homotopy::ComplexLanes<4>* fd) const {
  using L = homotopy::ComplexLanes<8>;
  const L T = join_lanes(tau, tau);
  PairLanes groups[kPairGroups];
  for (int g = 0; g < kPairGroups; ++g) {
    const int k = 2 * g;  // p_j = a_j + tau d_j at positions k and k + 1, for the four points
    auto along = [&](int first) { return spread_lanes(d[first + k], d[first + k + 1]); };
    auto on_line = [&](int first) { return spread_lanes(a[first + k], a[first + k + 1]) + T * along(first); };
    PairLanes& P = groups[g];
    P.Q = on_line(index_Q(1));
    P.S = on_line(index_S(1));
    P.Qb = on_line(index_Qb(1));
    P.Sb = on_line(index_Sb(1));
    if (fd) {
      P.dQ = along(index_Q(1));
      P.dS = along(index_S(1));
      P.dQb = along(index_Qb(1));
      P.dSb = along(index_Sb(1));
    }
  }
  evaluate_stephenson_pairs(x, groups, f, jx, fd);
}

void SynthesisSystem::evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const {
  evaluate_system(x, p, f, jx, jp);
}

void SynthesisSystem::evaluate(const homotopy::ComplexDD* x, const homotopy::ComplexDD* p,
                               homotopy::ComplexDD* f, homotopy::ComplexDD* jx,
                               homotopy::ComplexDD* jp) const {
  evaluate_system(x, p, f, jx, jp);
}

double relative_residual(const Unknowns& x, const Parameters& p) {
  double worst = 0;
  for (int j = 1; j <= kPositions; ++j) {
    const auto e = equation_parts(x.data(), p[index_Q(j)], p[index_S(j)], p[index_Qb(j)], p[index_Sb(j)]);
    const double scale = std::abs(e.N * e.Nb) + std::norm(e.Delta);
    worst = std::max(worst, std::abs(e.E) / (scale > 0 ? scale : 1.0));
  }
  return worst;
}

}  // namespace sixbar::mechanism

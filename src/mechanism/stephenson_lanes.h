#pragma once
// The Stephenson II system several positions at a time, in lanes: the hot path of every parameter
// homotopy. The ten positions are split into groups, each evaluated in one lane type; a group's lanes past
// position 10 repeat it and their results are dropped.
// - In double with 512-bit vectors (AVX-512): positions 1-8 in lanes of eight, 9-10 in lanes of two. On
//   such a CPU eight lanes cost about what four do (docs/benchmarks.md, "Eleventh session").
// - In double otherwise: 1-4, 5-8 and 9-10 in lanes of four (homotopy::ComplexLanes<4>).
// - In double-double: 1-4, 5-8 and 9-10 in homotopy::ComplexDDLanes.
// SynthesisSystem fills the lanes from its 40 parameters, TaskSpaceSystem from its task-space coordinates
// directly, without the 40 parameters in between.
#include <algorithm>
#include <complex>
#include <tuple>
#include <type_traits>

#include "homotopy/complex_lanes.h"
#include "homotopy/dd_lanes.h"

namespace sixbar::mechanism {

// The parameters of one group of positions and, for a directional derivative, their direction.
template <class L>
struct PositionLanesT {
  L Q, S, Qb, Sb;
  L dQ, dS, dQb, dSb;
};

#if defined(__AVX512F__)
using PositionGroups =
    std::tuple<PositionLanesT<homotopy::ComplexLanes<8>>, PositionLanesT<homotopy::ComplexLanes<2>>>;
#else
using PositionGroups = std::tuple<PositionLanesT<homotopy::ComplexLanes<4>>, PositionLanesT<homotopy::ComplexLanes<4>>,
                                  PositionLanesT<homotopy::ComplexLanes<4>>>;
#endif
using PositionLanesDD = PositionLanesT<homotopy::ComplexDDLanes>;
using PositionGroupsDD = std::tuple<PositionLanesDD, PositionLanesDD, PositionLanesDD>;

// Four points at once, for the lock-step tracker (System::evaluate_on_line): group g holds positions 2g
// and 2g+1 of the four points, position 2g in lanes 0-3 and 2g+1 in lanes 4-7 (point l in lanes l and
// l+4). Every lane is used, and the two halves of a group's result are rows 2g and 2g+1 of the four points
// in BatchLU's lanes: nothing is transposed.
using PairLanes = PositionLanesT<homotopy::ComplexLanes<8>>;
inline constexpr int kPairGroups = 5;
// Lanes 0-3 = lo, 4-7 = hi; the halves back.
inline homotopy::ComplexLanes<8> join_lanes(const homotopy::ComplexLanes<4>& lo, const homotopy::ComplexLanes<4>& hi) {
  return {__builtin_shufflevector(lo.re, hi.re, 0, 1, 2, 3, 4, 5, 6, 7),
          __builtin_shufflevector(lo.im, hi.im, 0, 1, 2, 3, 4, 5, 6, 7)};
}
// Lanes 0-3 = a, 4-7 = b.
inline homotopy::ComplexLanes<8> spread_lanes(std::complex<double> a, std::complex<double> b) {
  return join_lanes(homotopy::ComplexLanes<4>(a), homotopy::ComplexLanes<4>(b));
}
inline homotopy::ComplexLanes<4> low_half(const homotopy::ComplexLanes<8>& v) {
  return {__builtin_shufflevector(v.re, v.re, 0, 1, 2, 3), __builtin_shufflevector(v.im, v.im, 0, 1, 2, 3)};
}
inline homotopy::ComplexLanes<4> high_half(const homotopy::ComplexLanes<8>& v) {
  return {__builtin_shufflevector(v.re, v.re, 4, 5, 6, 7), __builtin_shufflevector(v.im, v.im, 4, 5, 6, 7)};
}

// f(group, first) for each group in order, `first` the index (0-based) of the group's first position.
template <class Groups, class F>
void for_each_group(Groups& groups, F&& f) {
  int first = 0;
  std::apply(
      [&](auto&... group) {
        ((f(group, first), first += std::decay_t<decltype(group.Q)>::kWidth), ...);
      },
      groups);
}

// Lanes k, k+1, ... of v (indices clamped to last): consecutive complex numbers, deinterleaved.
template <class L>
L load_lanes(const std::complex<double>* v, int k, int last) {
  typename L::Vector re, im;
  for (int l = 0; l < L::kWidth; ++l) {
    const std::complex<double> z = v[std::min(k + l, last)];
    re[l] = z.real();
    im[l] = z.imag();
  }
  return L(re, im);
}
template <class L>
L load_lanes(const homotopy::ComplexDD* v, int k, int last) {
  static_assert(L::kWidth == 4, "double-double lanes come in fours");
  return homotopy::make_lanes(v[k], v[std::min(k + 1, last)], v[std::min(k + 2, last)], v[std::min(k + 3, last)]);
}

// f = E_1..E_10 at x; jx (column-major 10 x 10) when non-null; fdp[i] = sum_l dE_i/dp_l dp_l when non-null
// (the directions of the groups are read only then). In double, and in double-double for the second pass,
// the refinement's Newton step and the corrector's residuals.
void evaluate_stephenson_lanes(const std::complex<double>* x, const PositionGroups& groups, std::complex<double>* f,
                               std::complex<double>* jx, std::complex<double>* fdp);
void evaluate_stephenson_lanes(const homotopy::ComplexDD* x, const PositionGroupsDD& groups, homotopy::ComplexDD* f,
                               homotopy::ComplexDD* jx, homotopy::ComplexDD* fdp);
// The same for four points x (x[k]: x_k of the four) in the kPairGroups groups above: f[i], jx[i + 10 k]
// and fdp[i] in lanes of the four points (those pointers may be null as above).
void evaluate_stephenson_pairs(const homotopy::ComplexLanes<4>* x, const PairLanes* groups,
                               homotopy::ComplexLanes<4>* f, homotopy::ComplexLanes<4>* jx,
                               homotopy::ComplexLanes<4>* fdp);

}  // namespace sixbar::mechanism

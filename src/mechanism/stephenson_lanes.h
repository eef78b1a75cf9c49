#pragma once
// The Stephenson II system four positions at a time: positions 1-4, 5-8 and 9-10 (lanes 2 and 3 of the
// last group repeat position 10, their results dropped), in double (homotopy::ComplexLanes<4>) and in
// double-double (homotopy::ComplexDDLanes). The hot path of every parameter homotopy:
// SynthesisSystem fills the lanes from its 40 parameters, TaskSpaceSystem from its task-space coordinates
// directly, without the 40 parameters in between.
#include <complex>

#include "homotopy/complex_lanes.h"
#include "homotopy/dd_lanes.h"

namespace sixbar::mechanism {

using Lanes = homotopy::ComplexLanes<4>;

inline constexpr int kLaneGroups = 3;

// The parameters of one group of four positions and, for a directional derivative, their direction.
template <class L>
struct PositionLanesT {
  L Q, S, Qb, Sb;
  L dQ, dS, dQb, dSb;
};
using PositionLanes = PositionLanesT<Lanes>;
using PositionLanesDD = PositionLanesT<homotopy::ComplexDDLanes>;

// Lanes k..k+3 of v (clamped to v[last]): four consecutive complex numbers, deinterleaved.
inline Lanes load_lanes(const std::complex<double>* v, int k, int last) {
  const std::complex<double> a = v[k], b = v[k + 1 <= last ? k + 1 : last], c = v[k + 2 <= last ? k + 2 : last],
                             d = v[k + 3 <= last ? k + 3 : last];
  return Lanes(Lanes::Vector{a.real(), b.real(), c.real(), d.real()}, Lanes::Vector{a.imag(), b.imag(), c.imag(), d.imag()});
}

inline homotopy::ComplexDDLanes load_lanes(const homotopy::ComplexDD* v, int k, int last) {
  return homotopy::make_lanes(v[k], v[k + 1 <= last ? k + 1 : last], v[k + 2 <= last ? k + 2 : last],
                              v[k + 3 <= last ? k + 3 : last]);
}

// x broadcast to the four lanes.
inline Lanes broadcast_lanes(const std::complex<double>& x) { return Lanes(x); }
inline homotopy::ComplexDDLanes broadcast_lanes(const homotopy::ComplexDD& x) { return homotopy::make_lanes(x, x, x, x); }

// f = E_1..E_10 at x; jx (column-major 10 x 10) when non-null; fdp[i] = sum_l dE_i/dp_l dp_l when non-null
// (the directions of the groups are read only then). In double, and in double-double for the second pass,
// the refinement's Newton step and the corrector's residuals.
void evaluate_stephenson_lanes(const std::complex<double>* x, const PositionLanes* groups, std::complex<double>* f,
                               std::complex<double>* jx, std::complex<double>* fdp);
void evaluate_stephenson_lanes(const homotopy::ComplexDD* x, const PositionLanesDD* groups, homotopy::ComplexDD* f,
                               homotopy::ComplexDD* jx, homotopy::ComplexDD* fdp);

}  // namespace sixbar::mechanism

#pragma once
// Newton's method deflated at known roots, in double-double: finds a root of F(x; p) = 0 near a known one
// without converging back to it. Where two paths of a homotopy end at one nonsingular point, one of them
// jumped, and a solution was missed; when the two solutions of a near-double pair are that close, the
// missed one lies next to the one found twice, and deflated Newton started around it finds it.
//
// The deflated map is M(x) = m(x) F(x) with m(x) = ||x - r||^-power + shift for each known root r (Farrell,
// Birkisson & Funke, SIAM J. Sci. Comput. 37(4), 2015). Its Newton step is the undeflated step s scaled by
// 1 / (1 - Dm(s) / m), with m's real directional derivative Dm; a root of M is a root of F other than r.
#include <cstdint>
#include <optional>
#include <vector>

#include "homotopy/system.h"

namespace sixbar::homotopy {

struct DeflationOptions {
  int max_iterations = 80;
  // Power 1, not Farrell's usual 2: seen from afar a near-double pair is a double root, where F/||x - r||^2
  // tends to a nonzero constant and its Newton step is unbounded; F/||x - r|| still vanishes at the twin.
  double power = 1;
  double shift = 1;
  // Relative radii of the start points around the known root (each coordinate moved by radius * max(1, |r_k|)
  // in a random complex direction), and how many starts at each radius.
  std::vector<double> radii = {1e-3, 1e-2};
  int starts_per_radius = 4;
  // A root is accepted when the undeflated Newton update in double-double falls below `converged`
  // (relative), or stops shrinking below `noise_floor` (the floor of a root of condition 1e12 is about
  // 1e-20), and it lies farther than `distinct` (relative) from every known root.
  double converged = 1e-24;
  double noise_floor = 1e-14;
  double distinct = 1e-9;
  std::uint64_t seed = 1;
};

// A root of F(x; p) other than the `known` roots (n values each), searched from starts around known[0].
// Returns the root in double (rounded from double-double), or nothing when no start converged to a new one.
std::optional<std::vector<Complex>> deflated_root_near(const System& system, const std::vector<Complex>& p,
                                                       const std::vector<std::vector<Complex>>& known,
                                                       const DeflationOptions& options = {});

}  // namespace sixbar::homotopy

#pragma once
// The nine-point four-bar problem solved by monodromy and checked against what is known of it
// (Wampler, Morgan & Sommese 1992: 8652 nonsingular solutions, 1442 orbits of the order-6 group).
// Used by the validation test and by bench/fourbar_nine_point; docs/validation.md has the numbers.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "homotopy/monodromy.h"
#include "support/validation/fourbar_nine_point.h"

namespace sixbar::validation {

inline constexpr std::size_t kNinePointSolutions = 8652;

enum class NinePointForm {
  eliminated,  // 8 unknowns, the cognate group of order 6: 1442 orbits
  standard,    // 24 unknowns, the dyad swap of order 2: 4326 orbits
};

struct NinePointSolveOptions {
  NinePointForm form = NinePointForm::eliminated;
  std::uint64_t seed = 1;       // the start pair; the monodromy graph uses it too
  int threads = 0;              // 0: all cores
  double time_budget_seconds = std::numeric_limits<double>::infinity();
  homotopy::TrackerOptions tracker;
  std::function<void(const homotopy::MonodromyProgress&)> progress;
};

// What the checks of a solution set found. A set passes when solutions = 8652 and the four failure
// counts are zero.
struct NinePointVerification {
  std::size_t solutions = 0;       // distinct solutions of the 24-unknown form after expanding the orbits
  std::size_t duplicates = 0;      // expanded points equal to one already in the set (orbits overlapping)
  std::size_t undefined = 0;       // representatives whose orbit or rotations are undefined (x = y, Delta = 0)
  std::size_t bad_residual = 0;    // points Newton does not confirm as roots (see verify_nine_point_set)
  std::size_t not_closed = 0;      // group images (all 6, cognates with the displacements) not in the set
  std::size_t closure = 0;         // size of the set once closed under the six maps (= solutions if closed)
  double max_residual = 0;         // relative_residual of the expanded points as found
  double max_correction = 0;       // largest Newton correction, relative to max(1, |x|)
  double max_refined_residual = 0; // relative_residual after the Newton steps
  bool passed(std::size_t expected = kNinePointSolutions) const {
    return solutions == expected && duplicates == 0 && undefined == 0 && bad_residual == 0 && not_closed == 0;
  }
};

// Expands representatives of the given form by the group its monodromy used (CognateGroupAction or
// DyadSwapAction) and lifts every member to the 24 unknowns. Each point then takes two Newton steps on the
// standard form: it counts as a root when the steps move it by at most max_correction (relative) and leave
// a relative residual of at most residual_tolerance. The refined points must be pairwise distinct
// (relative distance duplicate_tolerance) and the set closed under all six maps of nine_point_orbit at
// these parameters.
NinePointVerification verify_nine_point_set(NinePointForm form, const std::vector<Complex>& representatives,
                                            const std::vector<Complex>& parameters,
                                            double residual_tolerance = 1e-12, double max_correction = 1e-6,
                                            double duplicate_tolerance = 1e-7);

struct NinePointSolveResult {
  homotopy::MonodromyResult monodromy;
  NinePointVerification verification;
  double seconds = 0;  // wall time of the monodromy
};

// A random start pair (random_nine_point_start_pair(seed)), monodromy with the form's group, then
// verify_nine_point_set on what it found.
NinePointSolveResult solve_nine_point(const NinePointSolveOptions& options);

}  // namespace sixbar::validation

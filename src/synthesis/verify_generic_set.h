#pragma once
// Independent checks of a stored generic solution set (`sixbar verify`, docs/generic-set.md): every
// solution of every expanded orbit solves the system at the set's parameters, the 6N solutions are
// distinct, each orbit has 6 distinct members; and the orbit-level comparison of two sets at the same
// parameters (two runs, or a set against a reference). Nothing is tracked: a set is judged as stored.
#include <cstddef>
#include <string>
#include <vector>

#include "synthesis/generic_set.h"

namespace sixbar::synthesis {

struct VerifyOptions {
  // mechanism::relative_residual above this fails. 1e-12 is zero to round-off; the group images of a
  // refined endpoint are computed in double, and a corrupted or wrong point reads O(1e-3) or worse, so
  // the report's max_residual says more than the pass/fail line.
  double residual_tolerance = 1e-6;
  // Two solutions are the same when homotopy::SolutionStore says so at this relative tolerance (the
  // monodromy's own, homotopy::MonodromyOptions).
  double duplicate_tolerance = 1e-7;
  bool conditions = true;  // the 1-norm condition number of dE/dx at every solution (~2 us each)
};

struct GenericSetVerification {
  std::size_t orbits = 0, solutions = 0;
  // Residuals: the largest mechanism::relative_residual (infinite for a non-finite one) and where.
  double max_residual = 0;
  std::size_t worst_residual_solution = 0;  // index in expand_orbits order (orbit = index / 6)
  std::size_t residuals_above_tolerance = 0;
  // Above the tolerance through the rounding to double alone (not counted above): Newton in double-double
  // from the point converges and returns it unchanged, up to 4 ulp.
  std::size_t residuals_rounding_limited = 0;
  // Condition numbers ||J^-1||_1 max(1, ||J||_1) of J = dE/dx (homotopy::PathResult::condition); infinite
  // where J is numerically singular. 0 when not computed.
  double max_condition = 0;
  std::size_t worst_condition_solution = 0;
  // Closure under the group: orbits where a map is undefined (H = G), and orbits whose 6 members are
  // not pairwise distinct at duplicate_tolerance (the group does not act freely there).
  std::size_t degenerate_orbits = 0;
  std::size_t orbits_with_repeated_members = 0;
  // Distinctness across orbits: orbits that share a member with an earlier orbit (an orbit stored twice,
  // or two representatives of one orbit), and the expanded solutions that repeat one of another orbit.
  std::size_t duplicate_orbits = 0;
  std::size_t duplicate_solutions = 0;
  std::vector<std::size_t> duplicate_orbit_examples;  // the first few such orbits (index of the later one)

  // Names of the failing checks ("residual", "orbits", "duplicates"); empty when the set passes.
  std::vector<std::string> failures() const;
  bool passed() const { return failures().empty(); }
};

GenericSetVerification verify_generic_set(const GenericSet& set, const VerifyOptions& options = {});

struct GenericSetComparison {
  bool same_parameters = false;
  double parameter_difference = 0;  // max_k |p_k - q_k| / max(1, |p_k|)
  // Orbits of the first set that match no orbit of the second, and the reverse (indices of
  // representatives); an orbit matches when any of its 6 members equals a member of the other's orbit.
  // Empty when the parameters differ (nothing is compared).
  std::vector<std::size_t> only_in_first, only_in_second;
};

// Parameters are the same when they agree to parameter_tolerance (relative); only then are orbits
// compared, at `tolerance` (homotopy::SolutionStore).
GenericSetComparison compare_generic_sets(const GenericSet& first, const GenericSet& second, double tolerance = 1e-7,
                                          double parameter_tolerance = 1e-12);

}  // namespace sixbar::synthesis

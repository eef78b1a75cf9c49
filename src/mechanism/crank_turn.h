#pragma once
// A full turn of the crank: the configurations of docs/equations.md §4 continued over phi in [0, 2 pi) into
// branches, with the turning points where two real configurations meet and become complex, and the
// circuits (connected components of the real configuration curve) that join branches at turning points.
//
// Definitions (docs/mechanism.md):
// - a branch is a maximal continuous family of real configurations along which phi increases and no two
//   configurations meet; it ends at turning points, or it is closed (the crank turns fully on it and
//   comes back to its start after `turns` crank turns);
// - a circuit is a set of branches joined at their turning points.
#include <vector>

#include "mechanism/linkage.h"
#include "mechanism/position_analysis.h"

namespace sixbar::mechanism {

// How the positions are found at each crank angle.
enum class CrankTurnMethod {
  // The sextic from its Laurent form in Q (sextic_family.h), its roots continued from the previous crank
  // angle by Aberth's iteration, real configurations refined on the loop equations (real_configuration.h)
  // so that crossing branches keep their coupler angles; eigenvalues only to start or where Aberth fails;
  // light steps (light_steps) where no root is near a change. The same grid and decisions as reference.
  tracked,
  // The first implementation, kept to check the tracked one against: companion-matrix eigenvalues at every
  // crank angle, the least-distance assignment over the 720 permutations at every step, real = within
  // real_tolerance of |S| = 1, R = N / Delta. It chatters where real branches cross (docs/mechanism.md).
  reference,
};

struct CrankTurnOptions {
  CrankTurnMethod method = CrankTurnMethod::tracked;
  int steps = 720;                // largest step 2 pi / steps
  double min_step = 1e-9;         // the adaptive step never goes below this (radians)
  double match_ratio = 0.25;      // a step is accepted when every root moves less than this fraction of
                                  // the smallest distance between two roots (chordal metric)
  double turning_tolerance = 1e-12;  // bisection width for turning points (radians)
  // Tracked: roots within this of |S| = 1 are tried as real configurations by Newton on the loop
  // equations (a double root at a crossing splits off the circle by ~sqrt(round-off)).
  double candidate_tolerance = 1e-4;
  int max_solves = 20000;  // hard cap on full position solves; a typical linkage needs 200-500 (reference:
                           // 800-2,000); at most light_steps light samples follow each
  // Tracked: at most this many samples in a row continued by Newton on the loop equations alone, without
  // the sextic, where no root is near a change (0: the sextic at every sample).
  int light_steps = 7;
  PositionOptions positions;
};

enum class TraceStatus {
  complete,         // phi went round the full turn
  cut_at_max_solves,  // the cap on solves was reached at CrankTurn::traced_to: the rest of the turn is missing
};

struct TurningPoint {
  double phi = 0;  // in [0, 2 pi)
  double psi = 0;  // the double root's arg S, in (-pi, pi]
};

struct Branch {
  // Along the branch phi increases; it is cumulative (it passes 2 pi when the branch crosses phi = 0) and
  // psi is unwrapped (continuous). A branch that ends at turning points starts and ends with them.
  std::vector<double> phi, psi;
  std::vector<Configuration> configurations;  // S, R, T, U at each sample (the turning points' included)
  bool closed = false;   // the crank fully rotates on this branch
  int turns = 0;         // for a closed branch, crank turns before it repeats (usually 1)
  int start_turning_point = -1, end_turning_point = -1;  // indices into CrankTurn::turning_points
  int circuit = -1;
};

struct CrankTurn {
  std::vector<Branch> branches;
  std::vector<TurningPoint> turning_points;
  int num_circuits = 0;
  int samples = 0;    // crank angles at which the sextic was solved
  int continued = 0;  // grid samples continued without the sextic (CrankTurnOptions::light_steps)
  TraceStatus status = TraceStatus::complete;
  double traced_to = 0;  // 2 pi when complete; where the trace was cut otherwise (branches end there, open)
};

CrankTurn trace_crank_turn(const Linkage& linkage, const CrankTurnOptions& options = {});

// Where a configuration (phi, psi) sits: the branch whose real configuration at phi is nearest to psi,
// and the branch's cumulative phi there. `psi_error` is |psi - psi_branch(phi)| wrapped to [0, pi], from
// the sextic solved at phi (not from interpolation).
struct BranchLocation {
  int branch = -1;      // -1 when there is no real configuration at phi
  double phi = 0;       // cumulative phi on the branch
  double psi = 0;       // unwrapped psi of the branch at that phi
  double psi_error = 0;
};
BranchLocation locate(const CrankTurn& turn, const Linkage& linkage, double phi, double psi,
                      const PositionOptions& options = {});

// psi of a branch at crank angle phi (taken modulo the branch's phi range for a closed branch), unwrapped
// consistently with the branch, from the sextic solved at phi. NaN when phi is outside an open branch.
double branch_psi(const CrankTurn& turn, int branch, const Linkage& linkage, double phi,
                  const PositionOptions& options = {});

// Wraps an angle to (-pi, pi].
double wrap_angle(double angle);

}  // namespace sixbar::mechanism

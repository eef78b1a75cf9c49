#pragma once
// The samples of a crank turn (crank_turn.h) and what fills them: at each crank angle the 6 roots of the
// position sextic in slots, slot i continuing slot i of the previous sample; the distances the step
// control and the assignment use (docs/mechanism.md); and the two solvers of CrankTurnMethod.
#include <array>
#include <vector>

#include "mechanism/crank_turn.h"
#include "mechanism/position_analysis.h"
#include "mechanism/sextic_family.h"

namespace sixbar::mechanism {

inline constexpr int kSlots = 6;
using Slots = std::array<Configuration, kSlots>;  // an infinite S marks a root lost to a degree drop
using Roots = std::array<Complex, kSlots>;

bool finite_point(Complex z);

// Chordal distance of S plus that of R (R ignored where not finite), so that two branches crossing in psi
// with different coupler angles pass through each other instead of swapping.
double configuration_distance(const Configuration& a, const Configuration& b);

// All configurations at phi by solve_positions, in no particular order (the reference method).
Slots solve_slots(const Linkage& linkage, double phi, const PositionOptions& options);

// The permutation perm (slot perm[i] of `to` continues slot i of `from`) of least total
// configuration_distance, and in *max_move its largest move of a root involving a real configuration.
std::array<int, kSlots> best_matching(const Slots& from, const Slots& to, double* max_move);

// The smallest configuration_distance between two roots, one of them real (infinity when none is).
double min_separation(const Slots& s);
// A lower bound of it with one square root.
double separation_lower_bound(const Slots& s);
// The largest configuration_distance of a root involving a real configuration, slot by slot.
double identity_move(const Slots& from, const Slots& next);
int real_slot_count(const Slots& s);

// Starting roots at phi on the line through the roots of two samples (slot by slot; b's where a root is
// infinite): the continued roots then start O(h^2) rather than O(h) from the new ones.
Roots predict_roots(const Slots& a, double phi_a, const Slots& b, double phi_b, double phi);

// The samples of a crank turn: slot i at phis[k] continues slot i at phis[k - 1].
struct CrankSamples {
  std::vector<double> phis;
  std::vector<Slots> slots;
  std::array<int, kSlots> wrap{};  // slot i at phi = 2 pi is slot wrap[i] at phi = 0
  bool complete = true;
  int solves = 0;
  int continued = 0;  // samples continued by Newton on the loop equations alone (light steps)
};

// Fills the slots at a crank angle.
class PositionSolver {
 public:
  virtual ~PositionSolver() = default;
  virtual Slots start(double phi) = 0;
  // From `start` (the predicted roots); *in_order says whether slot i continues start[i].
  virtual Slots solve(double phi, const Roots& start, bool* in_order) = 0;
  // A sample at phi without the sextic's roots, where that is safe; false where it is not.
  virtual bool light_step(const CrankSamples& t, double phi, int since_full, Slots* out) const = 0;
};

// The reference solver: companion eigenvalues at every crank angle, in no particular order.
class ReferenceSolver final : public PositionSolver {
 public:
  ReferenceSolver(const Linkage& linkage, const PositionOptions& options) : linkage_(linkage), options_(options) {}
  Slots start(double phi) override { return solve_slots(linkage_, phi, options_); }
  Slots solve(double phi, const Roots& /*start*/, bool* in_order) override {
    *in_order = false;
    return solve_slots(linkage_, phi, options_);
  }
  bool light_step(const CrankSamples&, double, int, Slots*) const override { return false; }

 private:
  const Linkage& linkage_;
  const PositionOptions& options_;
};

// The tracked solver (CrankTurnMethod::tracked): roots continued from a nearby crank angle, in its order.
class TrackedSolver final : public PositionSolver {
 public:
  TrackedSolver(const Linkage& linkage, const CrankTurnOptions& options)
      : linkage_(linkage), family_(linkage), options_(options) {}
  Slots start(double phi) override;
  // Aberth's iteration from `start` keeps its order (*in_order); eigenvalues otherwise.
  Slots solve(double phi, const Roots& start, bool* in_order) override;
  // A sample without the sextic, where nothing can change before the next full solve. A run of up to
  // light_steps such samples starts after a full one only where every complex root is far from the
  // unit circle and every root pair involving a real one far apart, each by a margin of 4 (light_steps + 1)
  // times its rate of approach over the step: a pair meets like the square root of the crank angle left,
  // so it is 1/2 of its distance over its rate away, and this leaves twice the run. The real
  // configurations are continued by Newton on the loop equations from their quadratic prediction (the same
  // configurations a full solve gives); the complex roots are the prediction after one Newton step on the
  // sextic, which must move each by less than a tenth of its distance from the circle (they are used only
  // in the distances of the step control).
  bool light_step(const CrankSamples& t, double phi, int since_full, Slots* out) const override;

 private:
  // Roots far from |S| = 1 are complex. The others, nearest to the circle first, are refined on the loop
  // equations from each pairing of the two dyads' coupler rotations, best first; a root is real when one
  // converges close to it to a configuration no earlier root took (two roots at a crossing share psi and
  // take the two coupler angles).
  Slots classify(Complex Q, const Roots& z) const;
  // A complex configuration: R = N / Delta (eq. 38) for the matching; T and U are not needed.
  Configuration complex_configuration(Complex Q, Complex S) const;

  const Linkage& linkage_;
  const Unknowns x_ = linkage_.unknowns();
  SexticFamily family_;
  const CrankTurnOptions& options_;
};

}  // namespace sixbar::mechanism

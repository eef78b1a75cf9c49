#pragma once
// The finite nonsingular orbits that synthesis' final-stretch passes reach (synthesis/synthesize.h): each
// endpoint is expanded by the group (mechanism/symmetry.h) and stored once, its physical members
// (xb = conj(x)) become linkages, and an endpoint that lands on a stored point of another path's orbit is
// recorded as a duplicate arrival: two paths cannot end at one nonsingular point, so one of them jumped.
#include <cstddef>
#include <vector>

#include "homotopy/solution_store.h"
#include "homotopy/tracker.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"
#include "synthesis/synthesize.h"

namespace sixbar::synthesis {

class FiniteOrbits {
 public:
  // `final_stretch` and `refiner` refine, at the task, a member that is nearly physical (the group's
  // rational maps can magnify an endpoint's rounding).
  FiniteOrbits(const mechanism::Parameters& task, const homotopy::Homotopy& final_stretch,
               const homotopy::TrackerOptions& refiner, const SynthesisOptions& options);

  // The orbit of a finite nonsingular endpoint of `path`: its number (in order of arrival) and whether
  // the endpoint was new (false: the orbit of another path, and the index of the stored point it matched).
  struct Stored {
    std::size_t orbit;
    bool inserted;
    std::size_t point;
  };
  Stored store(const homotopy::PathResult& r, std::size_t path);
  // store(), recording a duplicate arrival where the orbit was another path's.
  void accept(const homotopy::PathResult& r, std::size_t path);
  // Newton refinement of x at the task (t = 0) with the refiner's options.
  homotopy::PathResult refine_at_task(const homotopy::Complex* x) { return refiner_.refine(x, 0.0); }

  std::size_t owner(std::size_t orbit) const { return orbit_path_[orbit]; }  // the path whose endpoint it is
  void set_owner(std::size_t orbit, std::size_t path) { orbit_path_[orbit] = path; }
  std::size_t finite_points() const { return finite_.size(); }
  const std::vector<DuplicateArrival>& duplicates() const { return duplicates_; }

  // Moves the linkages (each with its orbit's owner as path), the duplicates and the kept endpoints into
  // `result`.
  void move_into(SynthesisResult& result);

 private:
  const mechanism::Parameters& task_;
  const mechanism::StephensonGroupAction group_;
  const bool keep_finite_;
  const double physical_tolerance_;
  homotopy::Tracker refiner_;
  homotopy::SolutionStore finite_, physical_;
  std::vector<std::size_t> orbit_of_;       // per stored finite point: its orbit's number
  std::vector<std::size_t> orbit_path_;     // per orbit: the path whose endpoint it is
  std::vector<std::size_t> linkage_orbit_;  // per linkage
  std::vector<PhysicalSolution> linkages_;
  std::vector<DuplicateArrival> duplicates_;
  std::vector<homotopy::Complex> kept_;  // SynthesisOptions::keep_finite
  std::vector<homotopy::Complex> orbit_;
};

}  // namespace sixbar::synthesis

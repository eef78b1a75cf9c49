#include "synthesis/finite_orbits.h"

#include <algorithm>
#include <cmath>

namespace sixbar::synthesis {

namespace {
// A member this much beyond the physical tolerance is refined before it is judged (docs/benchmarks.md).
constexpr double kNearlyPhysical = 1e4;
}  // namespace

FiniteOrbits::FiniteOrbits(const mechanism::Parameters& task, const homotopy::Homotopy& final_stretch,
                           const homotopy::TrackerOptions& refiner, const SynthesisOptions& options)
    : task_(task),
      keep_finite_(options.keep_finite),
      physical_tolerance_(options.physical_tolerance),
      refiner_(final_stretch, refiner),
      finite_(mechanism::kNumUnknowns, options.duplicate_tolerance),
      physical_(mechanism::kNumUnknowns, options.duplicate_tolerance),
      orbit_(mechanism::kOrbitValues) {}

FiniteOrbits::Stored FiniteOrbits::store(const homotopy::PathResult& r, std::size_t path) {
  const int members = group_.orbit(r.x.data(), orbit_.data()) ? mechanism::kOrbitSize : 1;
  const std::size_t id = orbit_path_.size();
  for (int k = 0; k < members; ++k) {
    const homotopy::Complex* x = orbit_.data() + mechanism::kNumUnknowns * k;
    auto [index, inserted] = finite_.insert(x);
    if (!inserted) {
      if (k == 0) return {orbit_of_[index], false, index};
      continue;
    }
    if (k == 0) {
      orbit_path_.push_back(path);
      if (keep_finite_) kept_.insert(kept_.end(), x, x + 10);
    }
    orbit_of_.push_back(id);
    mechanism::Unknowns u;
    std::copy(x, x + 10, u.begin());
    if (!mechanism::is_physical(u, physical_tolerance_)) {
      // The other members are the group's maps of the endpoint, rational maps that can magnify its
      // rounding: one that is nearly physical is refined at the task before it is judged.
      if (k == 0 || !mechanism::is_physical(u, kNearlyPhysical * physical_tolerance_)) continue;
      const homotopy::PathResult refined = refiner_.refine(x, 0.0);
      if (!homotopy::is_success(refined.code)) continue;
      std::copy(refined.x.begin(), refined.x.end(), u.begin());
      if (!mechanism::is_physical(u, physical_tolerance_)) continue;
    }
    if (!physical_.insert(u.data()).second) continue;
    linkages_.push_back(
        {mechanism::linkage_from_unknowns(u), path, k, mechanism::relative_residual(u, task_), r.condition});
    linkage_orbit_.push_back(id);
  }
  return {id, true, 0};
}

void FiniteOrbits::accept(const homotopy::PathResult& r, std::size_t path) {
  const Stored stored = store(r, path);
  if (stored.inserted) return;
  double distance = 0, scale = 1;
  for (int k = 0; k < 10; ++k) {
    distance = std::max(distance, std::abs(r.x[k] - finite_[stored.point][k]));
    scale = std::max(scale, std::abs(r.x[k]));
  }
  duplicates_.push_back({path, orbit_path_[stored.orbit], distance / scale, r.condition});
}

void FiniteOrbits::move_into(SynthesisResult& result) {
  for (std::size_t j = 0; j < linkages_.size(); ++j) linkages_[j].path = orbit_path_[linkage_orbit_[j]];
  result.linkages = std::move(linkages_);
  result.duplicates = std::move(duplicates_);
  result.finite = std::move(kept_);
}

}  // namespace sixbar::synthesis

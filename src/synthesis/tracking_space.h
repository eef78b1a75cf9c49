#pragma once
// The space a generic set's paths are tracked in: the full parameter space of mechanism::SynthesisSystem
// (40 parameters) for a set at a generic point, or the task space (mechanism::TaskSpaceSystem, 20
// parameters) for a task-space set, whose paths must not leave it. Synthesis and planted preimages share it.
#include <stdexcept>
#include <vector>

#include "mechanism/synthesis_system.h"
#include "mechanism/task_space_system.h"
#include "synthesis/generic_set.h"

namespace sixbar::synthesis {

class TrackingSpace {
 public:
  // How far from the task space (|Qb_j Q_j - 1|, |Sb_j S_j - 1|) a point may lie and still be tracked to
  // within it: real tasks rounded to double sit at 1e-16, tasks read from text with 10 digits at 1e-10.
  // The e coordinates carry the difference, so the path still ends at the point itself.
  static constexpr double kTolerance = 1e-9;

  explicit TrackingSpace(const GenericSet& set) : task_space_(set.task_space) {}

  const homotopy::System& system() const {
    return task_space_ ? static_cast<const homotopy::System&>(task_space_system_) : full_system_;
  }
  // The coordinates there of a point of the 40-parameter space (mechanism::task_space_coordinates for a
  // task-space set). Throws std::invalid_argument, for a task-space set, for a point off the task space:
  // a complex task with Qb_j != 1/Q_j has solutions no path from the task space reaches.
  std::vector<Complex> coordinates(const std::vector<Complex>& p) const {
    if (!task_space_) return p;
    if (!mechanism::on_task_space(p, kTolerance))
      throw std::invalid_argument("a task-space generic set reaches parameters with Qb_j Q_j = Sb_j S_j = 1 only");
    return mechanism::task_space_coordinates(p);
  }
  std::vector<Complex> coordinates(const mechanism::Parameters& p) const {
    return coordinates(std::vector<Complex>(p.begin(), p.end()));
  }

 private:
  bool task_space_;
  mechanism::SynthesisSystem full_system_;
  mechanism::TaskSpaceSystem task_space_system_;
};

}  // namespace sixbar::synthesis

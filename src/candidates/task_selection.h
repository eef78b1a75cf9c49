#pragma once
// Task positions chosen on a joint function (paper Fig. 4): 11 crank angles phi_start + phi_j, phi_0 = 0,
// and psi_j = f(phi_start + phi_j) - f(phi_start), together with the function itself, so that later stages
// can measure the structural error between the points (docs/candidates.md, "Task positions").
#include <string>
#include <vector>

#include "mechanism/task_positions.h"
#include "trajectory/fourier_series.h"
#include "trajectory/joint_functions.h"

namespace sixbar::candidates {

// How the 11 crank angles are spread over one turn.
enum class Spacing {
  equal,      // phi_j = 2 pi j / 11: the default, every part of the turn weighs the same
  arclength,  // equal steps of arc length along the curve (phi, f(phi)): more points where f moves fast
  explicit_list,  // the 11 angles given by the user (relative to phi_start, the first 0)
};

const char* spacing_name(Spacing spacing);
// "equal", "arclength"; throws std::invalid_argument naming the accepted values otherwise.
Spacing parse_spacing(const std::string& name);

struct TaskSelection {
  Spacing spacing = Spacing::equal;
  double phi_start = 0;          // on the joint function's own axis
  std::vector<double> phi;       // explicit_list only: 11 angles from phi_start, phi[0] = 0, increasing
  // Empty when the selection can be used, otherwise a sentence naming what is wrong.
  std::string validate() const;
};

// One joint's task positions and the function they were taken from: the input of synthesis and of the
// candidates' analysis.
struct TaskSpec {
  trajectory::Joint joint = trajectory::Joint::A;
  double phi_start = 0;  // the function's crank angle at the linkage's phi = 0
  double psi_start = 0;  // f(phi_start)
  trajectory::FourierSeries target;
  mechanism::TaskPositions tasks;
  // psi that the linkage must produce at its own crank angle phi: f(phi_start + phi) - f(phi_start).
  double target_displacement(double phi) const { return target.value(phi_start + phi) - psi_start; }
};

// The crank angles (relative to phi_start, the first 0) of a selection on f; `selection` must validate.
std::vector<double> task_angles(const trajectory::FourierSeries& f, const TaskSelection& selection);

TaskSpec choose_task_positions(trajectory::Joint joint, const trajectory::FourierSeries& f,
                               const TaskSelection& selection);

// The largest |psi_j - (f(phi_start + phi_j) - f(phi_start))| over the 11 positions: 0 when the task
// positions lie on the target (a file written by hand may not).
double task_target_mismatch(const TaskSpec& spec);

}  // namespace sixbar::candidates

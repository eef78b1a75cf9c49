#pragma once
// The analysis of a Stephenson II function generator over a full crank turn, against its task positions
// and, optionally, the target function it should generate (issue 4, item 5; definitions in
// docs/mechanism.md): full rotation, the k-point count, order / branch / circuit defects, structural error,
// transmission angles, link-length ratio and footprint.
#include <functional>
#include <optional>
#include <vector>

#include "mechanism/crank_turn.h"
#include "mechanism/linkage.h"
#include "mechanism/task_positions.h"

namespace sixbar::mechanism {

struct AnalysisOptions {
  CrankTurnOptions crank_turn;
  double task_tolerance = 1e-6;  // a task position is reached when |psi_branch(phi_j) - psi_j| <= this
};

// A target joint function psi = f(phi) on its own axis; the linkage's phi = 0 sits at phi_start, so the
// linkage must produce psi(phi) = f(phi_start + phi) - f(phi_start).
struct TargetFunction {
  std::function<double(double)> f;
  double phi_start = 0;
};

struct TaskLocation {
  bool reached = false;  // a real configuration of the linkage at phi_j has psi_j (within task_tolerance)
  int branch = -1;       // branch of that configuration, -1 when not reached
  int circuit = -1;
  double branch_phi = 0;  // cumulative phi on the branch
  double psi_error = 0;   // |psi_branch(phi_j) - psi_j| for the nearest real configuration
};

struct Defects {
  bool circuit = false;  // reached task positions lie on more than one circuit
  bool branch = false;   // a circuit holds reached task positions on more than one of its branches
  bool order = false;    // a branch holds task positions that are not met in the order j = 0, 1, ...
  int unreached = 0;     // task positions with no real configuration of the linkage
};

struct TransmissionAngles {
  // The angle at joint G between G->C and G->D, and at H between H->C and H->F, in [0, pi] (radians),
  // over the working branch; 90 degrees is ideal, 0 or 180 is a locked dyad.
  double min = 0, max = 0;
  double min_G = 0, max_G = 0, min_H = 0, max_H = 0;
  // min(min, pi - max): how far the dyads stay from a locked position (pi / 2 at best).
  double margin() const;
};

struct Footprint {
  // Axis-aligned bounding box of all joints over the working branch, in units of |AB| = 1.
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

struct FunctionAnalysis {
  CrankTurn turn;
  int working_branch = -1;  // the branch through the initial configuration (phi, psi) = (0, 0)
  bool crank_fully_rotates = false;  // the working branch is closed: the crank turns fully on it

  std::vector<TaskLocation> tasks;  // one per task position, when tasks were given
  int task_points_reached = 0;      // k of the paper's "k-point mechanism"
  int task_points_branch = -1;      // the branch that achieves it
  Defects defects;
  double structural_error_at_tasks = 0;         // max_j |psi_working(phi_j) - psi_j|
  std::optional<double> structural_error;       // max over the working branch of |psi(phi) - target|
  double structural_error_phi = 0;              // where it occurs (cumulative phi on the working branch)

  TransmissionAngles transmission;
  double link_length_ratio = 0;
  Footprint footprint;
};

FunctionAnalysis analyze_function_generator(const Linkage& linkage, const TaskPositions* tasks = nullptr,
                                            const TargetFunction* target = nullptr,
                                            const AnalysisOptions& options = {});

// The k-point count of one branch: the largest number of task positions j_1 < j_2 < ... < j_k on it that
// are met in that order while the crank turns one way (either way) along the branch; on a closed branch
// the motion may start anywhere and goes once around. `branch_phi[m]` is the cumulative phi of the m-th
// listed task position (indices increasing), `period` the closed branch's phi period or 0 when open.
int ordered_task_count(const std::vector<double>& branch_phi, double period);

// psi(phi) on the working branch as a function, for task positions and structural error.
std::function<double(double)> output_function(const Linkage& linkage, const FunctionAnalysis& analysis,
                                              const PositionOptions& options = {});

}  // namespace sixbar::mechanism

#pragma once
// The 11 task positions of a Stephenson II function generator: pairs (phi_j, psi_j), j = 0..10, given as
// displacements from the first, so (phi_0, psi_0) = (0, 0) (paper Fig. 4, docs/equations.md §5), and the
// synthesis parameters they define.
#include <array>
#include <functional>
#include <vector>

#include "mechanism/synthesis_system.h"

namespace sixbar::mechanism {

inline constexpr int kTaskPositions = 11;

struct TaskPositions {
  std::array<double, kTaskPositions> phi{}, psi{};  // radians, phi[0] = psi[0] = 0
};

// The crank angles at which a joint function psi = f(phi) is sampled.
struct TaskSampling {
  double phi_start = 0;           // phi of the first position, on the joint function's own axis
  std::vector<double> phi_list;   // when it has 11 entries, these angles are used instead (any order)
};

// Samples psi = f(phi) at phi_start + 2 pi j / 11, j = 0..10 (equally spaced over one crank turn), or at
// the 11 angles of phi_list, and returns the displacements (phi_j - phi_0, f(phi_j) - f(phi_0)).
TaskPositions task_positions_from_function(const std::function<double(double)>& f,
                                           const TaskSampling& sampling = {});

// The parameters of the synthesis system for a real task: Q_j = e^{i phi_j}, S_j = e^{i psi_j},
// Qb_j = 1/Q_j, Sb_j = 1/S_j for j = 1..10 (paper eq. 31).
Parameters task_parameters(const TaskPositions& tasks);

}  // namespace sixbar::mechanism

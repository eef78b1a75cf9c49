#include "mechanism/task_positions.h"

#include <cmath>
#include <numbers>

namespace sixbar::mechanism {

TaskPositions task_positions_from_function(const std::function<double(double)>& f, const TaskSampling& sampling) {
  std::array<double, kTaskPositions> angles{};
  const bool listed = sampling.phi_list.size() == kTaskPositions;
  for (int j = 0; j < kTaskPositions; ++j)
    angles[j] = listed ? sampling.phi_list[j] : sampling.phi_start + 2 * std::numbers::pi * j / kTaskPositions;
  TaskPositions tasks;
  const double psi_0 = f(angles[0]);
  for (int j = 0; j < kTaskPositions; ++j) {
    tasks.phi[j] = angles[j] - angles[0];
    tasks.psi[j] = f(angles[j]) - psi_0;
  }
  tasks.phi[0] = tasks.psi[0] = 0;
  return tasks;
}

Parameters task_parameters(const TaskPositions& tasks) {
  Parameters p{};
  for (int j = 1; j <= kPositions; ++j) {
    const Complex Q = std::polar(1.0, tasks.phi[j]), S = std::polar(1.0, tasks.psi[j]);
    p[index_Q(j)] = Q;
    p[index_S(j)] = S;
    p[index_Qb(j)] = std::conj(Q);
    p[index_Sb(j)] = std::conj(S);
  }
  return p;
}

}  // namespace sixbar::mechanism

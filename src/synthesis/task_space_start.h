#pragma once
// A start pair on the task space (docs/generic-set.md, "The task-space set without the complete set"): a
// random complex linkage x and task rotations that make it a solution, all with Qb_j Q_j = Sb_j S_j = 1.
// Each E_j involves only (Q_j, S_j, Qb_j, Sb_j); with Qb_j = 1/Q_j and Sb_j = 1/S_j it is a Laurent
// polynomial in S_j (the sextic of the position analysis, paper §6, in complex numbers), so Q_j is drawn
// and S_j is one of its roots. Such a pair is a point of the incidence variety over the task space drawn
// independently of any monodromy graph, as the pairs of Plecnik and Fearing's finite root generation
// (J. Mechanisms Robotics 9(2), 2017) are.
#include <cstdint>

#include "synthesis/start_pair.h"

namespace sixbar::synthesis {

// x (10 unknowns) and the pair's point of the task space in mechanism::TaskSpaceSystem's coordinates
// w = [u, e] with e = 0 (40 values). The same seed gives the same pair.
StartPair random_task_space_start_pair(std::uint64_t seed);

}  // namespace sixbar::synthesis

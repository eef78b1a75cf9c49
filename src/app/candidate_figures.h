#pragma once
// Drawings of the best design candidates: the linkage in its initial configuration (paper Fig. 7) and
// every branch of psi(phi) over the target function and the task points (paper Fig. 4).
#include <filesystem>
#include <vector>

#include "candidates/evaluation.h"
#include "io/output_folder.h"

namespace sixbar::app {

// Stages best_N_linkage.svg and best_N_psi.svg for the first `count` ranked candidates; returns the names.
std::vector<std::string> draw_best_candidates(io::OutputFolder& out,
                                                        const candidates::Evaluation& evaluation,
                                                        const candidates::TaskSpec& spec, int count);

}  // namespace sixbar::app

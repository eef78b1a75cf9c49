#pragma once
// Planted cases kept in files, for tests and benches: one JSON object a line, {"linkage": {"C": [re, im],
// ..., "H": [re, im]}, "phi": [11], "psi": [11]} and anything else (bench/synthesis/hard_cases writes
// bench/synthesis/cases/hard-conditioned-40.jsonl), and how far apart two linkages are.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mechanism/linkage.h"
#include "mechanism/task_positions.h"

namespace sixbar::mechanism {

struct PlantedCase {
  Linkage linkage;
  TaskPositions tasks;
};

// Every case of the file, in order; throws std::runtime_error (unreadable file) or io::InputError (a line
// that is not a case) naming the file and line.
std::vector<PlantedCase> read_planted_cases(const std::string& path);

// The largest distance between corresponding joints.
inline double joint_distance(const Linkage& a, const Linkage& b) {
  return std::max({std::abs(a.C - b.C), std::abs(a.D - b.D), std::abs(a.F - b.F), std::abs(a.G - b.G),
                   std::abs(a.H - b.H)});
}

}  // namespace sixbar::mechanism

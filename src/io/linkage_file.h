#pragma once
// LINKAGE.json and TASKS.json: a Stephenson II function generator and its task positions (docs/mechanism.md).
//   LINKAGE.json: {"C": [re, im], "D": [...], "F": [...], "G": [...], "H": [...]}   (A = 0, B = 1)
//   TASKS.json:   {"phi": [...], "psi": [...]}   (radians, 11 entries each, phi[0] = psi[0] = 0)
// Errors are io::InputError naming the file and the field. Geometric degeneracy (coincident joints,
// collinear ternary links) is checked by the mechanism library, which knows the links.
#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include "io/json_file.h"

namespace sixbar::io {

struct LinkageJoints {
  std::complex<double> C, D, F, G, H;  // initial configuration, A = 0 and B = 1
};

struct TaskList {
  std::vector<double> phi, psi;  // 11 displacements from the first position, radians
};

inline constexpr int kTaskCount = 11;

LinkageJoints parse_linkage(const Json& json, const std::string& where);
LinkageJoints load_linkage_file(const std::filesystem::path& path);
Json linkage_to_json(const LinkageJoints& joints);
void save_linkage_file(const std::filesystem::path& path, const LinkageJoints& joints);

// Refuses lists that are not 11 long, that do not start at (0, 0) (within 1e-12), or hold NaN/infinity.
TaskList parse_tasks(const Json& json, const std::string& where);
TaskList load_tasks_file(const std::filesystem::path& path);
Json tasks_to_json(const TaskList& tasks);
void save_tasks_file(const std::filesystem::path& path, const TaskList& tasks);

}  // namespace sixbar::io

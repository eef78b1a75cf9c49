#pragma once
// The generator file (JSON, docs/generator-file.md): one chosen Stephenson II function generator for one
// joint of the chain, with its target function, task positions and analysis. What `sixbar generator`
// writes and `sixbar device` reads. Reading refuses unknown keys, missing keys, non-finite numbers and a
// degenerate linkage (mechanism::degeneracy), naming the file and the key.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/functions_file.h"
#include "io/json_file.h"
#include "io/linkage_file.h"
#include "trajectory/fourier_series.h"
#include "trajectory/joint_functions.h"

namespace sixbar::io {

inline constexpr const char* kGeneratorFormat = "sixbar-generator/1";

struct GeneratorDefects {
  bool circuit = false, branch = false, order = false;
  int unreached = 0;
};

// The synthesized linkage refined over the turn (docs/generator-file.md, "refined"): when present, the
// generator to build.
struct GeneratorRefinement {
  LinkageJoints linkage;
  double phi_start = 0, psi_start = 0;
  double structural_error = 0, rms_error = 0;
  double transmission_min = 0, transmission_max = 0;  // radians
  double link_length_ratio = 0;
  std::vector<double> meet_phi, meet_psi;  // where psi meets the target: from 0, increasing
  int iterations = 0;
};

struct GeneratorFile {
  trajectory::Joint joint = trajectory::Joint::A;
  LinkageJoints linkage;  // A = 0, B = 1, initial configuration = task position 0
  double phi_start = 0, psi_start = 0;
  trajectory::FourierSeries target;
  TaskList tasks;
  bool crank_fully_rotates = false;
  int k = 0;
  GeneratorDefects defects;
  double structural_error = 0, structural_error_at_tasks = 0;
  double transmission_min = 0, transmission_max = 0;  // radians
  double link_length_ratio = 0;
  std::optional<GeneratorRefinement> refined;

  // What to build: the refined linkage and its phi_start, psi_start when there is one, else the synthesized.
  const LinkageJoints& built_linkage() const { return refined ? refined->linkage : linkage; }
  double built_phi_start() const { return refined ? refined->phi_start : phi_start; }
  double built_psi_start() const { return refined ? refined->psi_start : psi_start; }
  double built_structural_error() const { return refined ? refined->structural_error : structural_error; }
};

GeneratorFile parse_generator(const Json& json, const std::string& origin);
GeneratorFile read_generator_file(const std::filesystem::path& path);

Json generator_to_json(const GeneratorFile& generator);
void write_generator_file(const std::filesystem::path& path, const GeneratorFile& generator);


}  // namespace sixbar::io

// Refinement of chosen generators (docs/candidates.md, "Refinement"): reads generator.json files (what
// `sixbar generator` and `sixbar design` write), refines each against its target over the turn, and prints
// the structural error before and after, the points where it meets the target, and the time.
//
//   ./build/bench/candidates/refinement_bench [--threads N] [--iterations N] [--ratio-growth X] [--reweightings N]
//       DIR/generator_A/generator.json ...
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "candidates/refinement.h"
#include "io/generator_file.h"

int main(int argc, char** argv) {
  using namespace sixbar;
  candidates::RefinementOptions options;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) options.threads = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--iterations") == 0 && i + 1 < argc) options.max_iterations = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--ratio-growth") == 0 && i + 1 < argc) options.max_link_length_ratio_growth = std::atof(argv[++i]);
    else if (std::strcmp(argv[i], "--reweightings") == 0 && i + 1 < argc) options.reweightings = std::atoi(argv[++i]);
    else files.push_back(argv[i]);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: refinement_bench [--threads N] [--iterations N] [--ratio-growth X] [--reweightings N] GENERATOR.json ...\n");
    return 2;
  }
  constexpr double kDeg = 180 / std::numbers::pi;
  std::printf("| joint | k | structural error before | after | RMS before | after | meets | transmission after | ratio before / after | steps | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& file : files) {
    const io::GeneratorFile g = io::read_generator_file(file);
    candidates::TaskSpec spec;
    spec.joint = g.joint;
    spec.phi_start = g.phi_start;
    spec.psi_start = g.psi_start;
    spec.target = g.target;
    for (int j = 0; j < mechanism::kTaskPositions; ++j) {
      spec.tasks.phi[j] = g.tasks.phi[std::size_t(j)];
      spec.tasks.psi[j] = g.tasks.psi[std::size_t(j)];
    }
    const mechanism::Linkage L{g.linkage.C, g.linkage.D, g.linkage.F, g.linkage.G, g.linkage.H};
    const auto start = std::chrono::steady_clock::now();
    const candidates::RefinedGenerator r = candidates::refine_generator(L, spec, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("| %c | %d | %.4g rad | %.4g rad | %.4g | %.4g | %zu | %.1f-%.1f deg | %.3g / %.3g | %d | %.2f |\n",
                trajectory::joint_letter(g.joint), g.k, r.before.structural_error, r.after.structural_error,
                r.before.rms_error, r.after.rms_error, r.meet_phi.size(), r.after.transmission.min * kDeg,
                r.after.transmission.max * kDeg, r.before.link_length_ratio, r.after.link_length_ratio, r.iterations,
                seconds);
  }
  return 0;
}

// Refinement of chosen generators (docs/candidates.md, "Refinement").
//
// Files mode: reads generator.json files (what `sixbar generator` and `sixbar design` write), refines each
// synthesized linkage against its target over the turn, and prints the structural error before and after,
// the points where it meets the target, and the time.
//
//   ./build/bench/candidates/refinement_bench [OPTIONS] DIR/generator_A/generator.json ...
//
// Pool mode: refines the first N candidates of a sweep's pool (DIR/generator_J/candidates.csv, in rank
// order, whose crank turns fully with the margin kept, one per cognate triple) and prints the best error
// after n = 1..N of them: what the sweep's --refine N would choose. The pool's sets must share the
// generator's phi_start (true of `sixbar design`'s two default sets).
//
//   ./build/bench/candidates/refinement_bench [OPTIONS] --pool DIR/generator_A --top 16
//
// OPTIONS: --threads N, --iterations N, --ratio-growth X, --reweightings N.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "candidates/refinement.h"
#include "io/generator_file.h"

namespace {

using namespace sixbar;

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

candidates::TaskSpec spec_of(const io::GeneratorFile& g) {
  candidates::TaskSpec spec;
  spec.joint = g.joint;
  spec.phi_start = g.phi_start;
  spec.psi_start = g.psi_start;
  spec.target = g.target;
  for (int j = 0; j < mechanism::kTaskPositions; ++j) {
    spec.tasks.phi[j] = g.tasks.phi[std::size_t(j)];
    spec.tasks.psi[j] = g.tasks.psi[std::size_t(j)];
  }
  return spec;
}

void files_mode(const std::vector<std::string>& files, const candidates::RefinementOptions& options) {
  constexpr double kDeg = 180 / std::numbers::pi;
  std::printf("| joint | k | structural error before | after | RMS before | after | meets | transmission after | ratio before / after | steps | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& file : files) {
    const io::GeneratorFile g = io::read_generator_file(file);
    const mechanism::Linkage L{g.linkage.C, g.linkage.D, g.linkage.F, g.linkage.G, g.linkage.H};
    const auto start = std::chrono::steady_clock::now();
    const candidates::RefinedGenerator r = candidates::refine_generator(L, spec_of(g), options);
    std::printf("| %c | %d | %.4g rad | %.4g rad | %.4g | %.4g | %zu | %.1f-%.1f deg | %.3g / %.3g | %d | %.2f |\n",
                trajectory::joint_letter(g.joint), g.k, r.before.structural_error, r.after.structural_error,
                r.before.rms_error, r.after.rms_error, r.meet_phi.size(), r.after.transmission.min * kDeg,
                r.after.transmission.max * kDeg, r.before.link_length_ratio, r.after.link_length_ratio, r.iterations,
                since(start));
  }
}

struct PoolRow {
  mechanism::Linkage linkage;
  std::string tier;
  std::string triple;
};

// The rows of candidates.csv in file (rank) order: the ten coordinates, the tier and the triple.
std::vector<PoolRow> read_pool(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
  auto column = [&](const char* name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error(path + ": no column " + name);
  };
  const std::size_t tier = column("tier"), triple = column("triple");
  std::vector<PoolRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream s(line); std::getline(s, line, ',');) cells.push_back(line);
    if (cells.size() < header.size() - 1) continue;
    std::vector<double> x(10);
    for (std::size_t i = 0; i < 10; ++i) x[i] = std::stod(cells[i]);
    rows.push_back({{{x[0], x[1]}, {x[2], x[3]}, {x[4], x[5]}, {x[6], x[7]}, {x[8], x[9]}}, cells[tier], cells[triple]});
  }
  return rows;
}

void pool_mode(const std::string& dir, int top, const candidates::RefinementOptions& options) {
  const io::GeneratorFile g = io::read_generator_file(dir + "/generator.json");
  const candidates::TaskSpec spec = spec_of(g);
  std::printf("| n | tier | structural error before | after | ratio after | steps | seconds | best after n | its ratio |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::set<std::string> triples;
  double best = 1e300, best_ratio = 0, total = 0;
  int n = 0;
  for (const PoolRow& row : read_pool(dir + "/candidates.csv")) {
    if (n >= top) break;
    if (row.tier != "usable" && row.tier != "working_branch" && row.tier != "fully_rotating") continue;
    if (!triples.insert(row.triple).second) continue;
    ++n;
    const auto start = std::chrono::steady_clock::now();
    const candidates::RefinedGenerator r = candidates::refine_generator(row.linkage, spec, options);
    const double seconds = since(start);
    total += seconds;
    if (r.after.structural_error < best) best = r.after.structural_error, best_ratio = r.after.link_length_ratio;
    std::printf("| %d | %s | %.4g | %.4g | %.3g | %d | %.2f | %.4g | %.3g |\n", n, row.tier.c_str(),
                r.before.structural_error, r.after.structural_error, r.after.link_length_ratio, r.iterations, seconds,
                best, best_ratio);
  }
  std::printf("\n%d candidates refined in %.1f s\n", n, total);
}

}  // namespace

int main(int argc, char** argv) {
  candidates::RefinementOptions options;
  std::vector<std::string> files;
  std::string pool;
  int top = 16;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--threads") == 0 && has_value) options.threads = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--iterations") == 0 && has_value) options.max_iterations = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--ratio-growth") == 0 && has_value) options.max_link_length_ratio_growth = std::atof(argv[++i]);
    else if (std::strcmp(argv[i], "--reweightings") == 0 && has_value) options.reweightings = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--pool") == 0 && has_value) pool = argv[++i];
    else if (std::strcmp(argv[i], "--top") == 0 && has_value) top = std::atoi(argv[++i]);
    else files.push_back(argv[i]);
  }
  if (const std::string why = options.validate(); !why.empty() || (files.empty() == pool.empty())) {
    std::fprintf(stderr, "%s\nusage: refinement_bench [OPTIONS] GENERATOR.json ...\n"
                         "       refinement_bench [OPTIONS] --pool DIR/generator_J [--top N]\n", why.c_str());
    return 2;
  }
  try {
    if (pool.empty()) files_mode(files, options);
    else pool_mode(pool, top, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "refinement_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}

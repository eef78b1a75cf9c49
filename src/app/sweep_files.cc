#include "app/sweep_files.h"

#include <cstdio>
#include <filesystem>

#include "io/candidates_file.h"
#include "io/input_error.h"

namespace sixbar::app {

namespace {

namespace fs = std::filesystem;

void write_sets_csv(const fs::path& path, const candidates::SearchResult& r) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw io::InputError(path.string() + ": cannot write file");
  std::fprintf(f, "set,spacing,phi_start,linkage_solutions,design_candidates,points_11,points_10,points_9,points_8,"
                  "points_7,points_6,fully_rotating,synthesis_seconds,analysis_seconds,best_k,best_structural_error\n");
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const auto& t = r.trials[i];
    const auto& c = t.table4;
    const bool has = t.best.has_value();
    std::fprintf(f, "%zu,%s,%.17g,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%.3f,%.3f,%d,%.9g\n", i + 1,
                 candidates::spacing_name(t.selection.spacing), t.selection.phi_start, c.linkage_solutions,
                 c.design_candidates, c.k_points(11), c.k_points(10), c.k_points(9), c.k_points(8), c.k_points(7),
                 c.k_points(6), c.fully_rotating, c.synthesis_seconds, c.analysis_seconds,
                 has ? r.pool[*t.best].metrics.k : 0, has ? r.pool[*t.best].metrics.structural_error : 0.0);
  }
  if (std::fclose(f) != 0) throw io::InputError(path.string() + ": write failed");
}

void write_pool_csv(const fs::path& path, const candidates::SearchResult& r, const candidates::RankingOptions& ranking) {
  candidates::CandidateSet set;
  std::vector<candidates::CandidateMetrics> metrics;
  for (const auto& p : r.pool) {
    set.candidates.push_back(p.candidate);
    metrics.push_back(p.metrics);
  }
  io::write_candidates_csv(path, set, metrics, r.ranked, ranking);
}

}  // namespace

io::GeneratorFile generator_record(const candidates::ChosenGenerator& g) {
  io::GeneratorFile f;
  f.joint = g.joint;
  f.linkage = {g.linkage.C, g.linkage.D, g.linkage.F, g.linkage.G, g.linkage.H};
  f.phi_start = g.spec.phi_start;
  f.psi_start = g.spec.psi_start;
  f.target = g.spec.target;
  f.tasks.phi.assign(g.spec.tasks.phi.begin(), g.spec.tasks.phi.end());
  f.tasks.psi.assign(g.spec.tasks.psi.begin(), g.spec.tasks.psi.end());
  const auto& m = g.metrics;
  f.crank_fully_rotates = m.crank_fully_rotates;
  f.k = m.k;
  f.defects = {m.defects.circuit, m.defects.branch, m.defects.order, m.defects.unreached};
  f.structural_error = m.structural_error;
  f.structural_error_at_tasks = m.structural_error_at_tasks;
  f.transmission_min = m.transmission.min;
  f.transmission_max = m.transmission.max;
  f.link_length_ratio = m.link_length_ratio;
  if (g.refined) {
    const candidates::RefinedGenerator& r = *g.refined;
    io::GeneratorRefinement& out = f.refined.emplace();
    out.linkage = {r.linkage.C, r.linkage.D, r.linkage.F, r.linkage.G, r.linkage.H};
    out.phi_start = r.phi_start;
    out.psi_start = r.psi_start;
    out.structural_error = r.after.structural_error;
    out.rms_error = r.after.rms_error;
    out.transmission_min = r.after.transmission.min;
    out.transmission_max = r.after.transmission.max;
    out.link_length_ratio = r.after.link_length_ratio;
    out.meet_phi = r.meet_phi;
    out.meet_psi = r.meet_psi;
    out.iterations = r.iterations;
  }
  return f;
}

void write_sweep_files(io::OutputFolder& out, const candidates::SearchResult& result,
                       const candidates::RankingOptions& ranking) {
  write_pool_csv(out.file("candidates.csv"), result, ranking);
  write_sets_csv(out.file("sets.csv"), result);
}

}  // namespace sixbar::app

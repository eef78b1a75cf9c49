#include "io/candidates_file.h"

#include <cstdio>

#include "io/input_error.h"

namespace sixbar::io {

const std::vector<std::string>& candidates_csv_columns() {
  static const std::vector<std::string> columns = {
      "re_C", "im_C", "re_D", "im_D", "re_F", "im_F", "re_G", "im_G", "re_H", "im_H",
      "rank", "tier", "k", "k_on_working_branch", "working_branch_tasks", "crank_fully_rotates",
      "structural_error", "structural_error_phi", "structural_error_at_tasks",
      "transmission_min", "transmission_max", "transmission_margin", "link_length_ratio",
      "circuit_defect", "branch_defect", "order_defect", "unreached",
      "branches", "circuits", "turning_points", "footprint_width", "footprint_height",
      "source", "triple", "problem"};
  return columns;
}

namespace {

std::string csv_text(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_row(std::FILE* f, std::size_t rank, const candidates::Candidate& c, const candidates::CandidateMetrics& m,
               const candidates::RankingOptions& ranking) {
  const auto& L = c.linkage;
  std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,", L.C.real(), L.C.imag(), L.D.real(),
               L.D.imag(), L.F.real(), L.F.imag(), L.G.real(), L.G.imag(), L.H.real(), L.H.imag());
  std::fprintf(f, "%zu,%s,%d,%d,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%d,%d,%d,%d,%d,%d,%.9g,%.9g,%s,%zu,%s\n",
               rank + 1, candidates::tier_name(candidates::tier_of(m, ranking)), m.k, int(m.k_on_working_branch),
               m.working_branch_tasks, int(m.crank_fully_rotates), m.structural_error, m.structural_error_phi,
               m.structural_error_at_tasks, m.transmission.min, m.transmission.max, m.transmission_margin(),
               m.link_length_ratio, int(m.defects.circuit), int(m.defects.branch), int(m.defects.order),
               m.defects.unreached, m.branches, m.circuits, m.turning_points, m.footprint.width(),
               m.footprint.height(), candidates::source_name(c.source), c.triple, csv_text(m.problem).c_str());
}

}  // namespace

void write_candidates_csv(const std::filesystem::path& path, const candidates::CandidateSet& set,
                          const std::vector<candidates::CandidateMetrics>& metrics,
                          const std::vector<std::size_t>& ranked, const candidates::RankingOptions& ranking) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path.string() + ": cannot write file");
  const auto& columns = candidates_csv_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(f, "%s%s", i ? "," : "", columns[i].c_str());
  std::fprintf(f, "\n");
  for (std::size_t r = 0; r < ranked.size(); ++r) write_row(f, r, set.candidates[ranked[r]], metrics[ranked[r]], ranking);
  if (std::fclose(f) != 0) throw InputError(path.string() + ": write failed");
}

Json table4_to_json(const candidates::Table4& t) {
  Json points = Json::object();
  for (int k = 11; k >= 6; --k) points[std::to_string(k)] = t.k_points(k);
  return Json{{"linkage_solutions", t.linkage_solutions}, {"design_candidates", t.design_candidates},
              {"points", points}, {"fully_rotating", t.fully_rotating},
              {"synthesis_seconds", t.synthesis_seconds}, {"analysis_seconds", t.analysis_seconds}};
}

void save_table4_file(const std::filesystem::path& path, const candidates::Table4& table) {
  save_json_file(path, table4_to_json(table));
}

}  // namespace sixbar::io

#pragma once
// The candidates stage's files (docs/candidates.md): candidates.csv, one row per design candidate in rank
// order, and table4.json, the paper's Table 4 counts for one synthesis.
#include <filesystem>
#include <vector>

#include "candidates/candidate_analysis.h"
#include "candidates/candidate_set.h"
#include "candidates/ranking.h"
#include "candidates/table4.h"
#include "io/json_file.h"

namespace sixbar::io {

// The header of candidates.csv: linkages.csv's ten columns, then the named metrics.
const std::vector<std::string>& candidates_csv_columns();

// Rows in the order of `ranked` (indices into set.candidates and metrics).
void write_candidates_csv(const std::filesystem::path& path, const candidates::CandidateSet& set,
                          const std::vector<candidates::CandidateMetrics>& metrics,
                          const std::vector<std::size_t>& ranked, const candidates::RankingOptions& ranking);

Json table4_to_json(const candidates::Table4& table);
void save_table4_file(const std::filesystem::path& path, const candidates::Table4& table);

}  // namespace sixbar::io

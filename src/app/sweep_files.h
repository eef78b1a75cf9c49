#pragma once
// The files of a generator sweep (docs/candidates.md): the pooled candidates.csv and sets.csv, one row
// per task-position set with its Table 4 counts and best candidate.
#include "candidates/generator_search.h"
#include "io/generator_file.h"
#include "io/output_folder.h"

namespace sixbar::app {

// The chosen generator as its file (docs/generator-file.md).
io::GeneratorFile generator_record(const candidates::ChosenGenerator& chosen);

void write_sweep_files(io::OutputFolder& out, const candidates::SearchResult& result,
                       const candidates::RankingOptions& ranking);

}  // namespace sixbar::app

#pragma once
// The files of a generator sweep (docs/candidates.md): the pooled candidates.csv and sets.csv, one row
// per task-position set with its Table 4 counts and best candidate.
#include "candidates/generator_search.h"
#include "device/packaging.h"
#include "io/generator_file.h"
#include "io/output_folder.h"

namespace sixbar::app {

// The chosen generator as its file (docs/generator-file.md).
io::GeneratorFile generator_record(const candidates::ChosenGenerator& chosen);

// The generator a file asks the device to build: the refined one when it has one.
device::GeneratorDesign generator_design(const io::GeneratorFile& generator);

void write_sweep_files(io::OutputFolder& out, const candidates::SearchResult& result,
                       const candidates::RankingOptions& ranking);

}  // namespace sixbar::app

#pragma once
// summary.json of `sixbar solve-system` (docs/solve-system.md): the system, how it was started, the path
// counts and seconds of the run, its largest residual and seed.
#include <complex>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "homotopy/solve.h"

namespace sixbar::io {

struct SolveSummaryFile {
  std::string system, file;  // the system's name and its input file
  std::vector<std::string> variables, parameters;
  bool parameter_homotopy = false;  // else from the total-degree start system, whose degrees are listed
  std::vector<int> degrees;
  homotopy::SolveSummary summary;
  double max_residual = 0;  // over the finite nonsingular solutions
  std::uint64_t seed = 1;
  std::vector<std::complex<double>> target_parameters;  // empty: a system without parameters
  bool deep_endgame = false;  // paths at infinity tracked once more with the deep endgame (--deep-endgame)
};

// Throws InputError when the file cannot be written.
void write_solve_summary(const std::filesystem::path& path, const SolveSummaryFile& file);

}  // namespace sixbar::io

#include "io/solve_summary_file.h"

#include "io/json_file.h"

namespace sixbar::io {

void write_solve_summary(const std::filesystem::path& path, const SolveSummaryFile& file) {
  const homotopy::SolveSummary& s = file.summary;
  Json json = {
      {"system", file.system},
      {"file", file.file},
      {"variables", file.variables},
      {"parameters", file.parameters},
      {"start", file.parameter_homotopy ? "parameter_homotopy" : "total_degree"},
      {"paths", s.paths},
      {"nonsingular_finite", s.nonsingular_finite},
      {"singular", s.singular},
      {"at_infinity", s.at_infinity},
      {"failed", s.failed},
      {"real", s.real},
      {"double_double_paths", s.double_double},
      {"max_residual", file.max_residual},
      {"seconds", s.seconds},
      {"paths_per_second", s.seconds > 0 ? static_cast<double>(s.paths) / s.seconds : 0.0},
      {"threads", s.threads},
      {"seed", file.seed},
      {"deep_endgame", file.deep_endgame},
  };
  if (!file.parameter_homotopy) json["degrees"] = file.degrees;
  if (!file.target_parameters.empty()) {
    Json target = Json::array();
    for (const std::complex<double> z : file.target_parameters) target.push_back({z.real(), z.imag()});
    json["target_parameters"] = target;
  }
  save_json_file(path, json);
}

}  // namespace sixbar::io

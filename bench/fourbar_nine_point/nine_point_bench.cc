// The nine-point four-bar path synthesis problem (Wampler, Morgan & Sommese 1992: 8652 solutions, 1442
// orbits of 6) solved by monodromy to saturation, then checked: every solution's residual, no
// duplicates, the set closed under the six maps. Prints the counts, paths, paths per solution, failures
// and wall time (docs/benchmarks.md, docs/validation.md).
//
//   nine_point_bench [--form eliminated|standard|both] [--threads N] [--seed S] [--budget SECONDS]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/validation/nine_point_solve.h"

namespace {

using namespace sixbar::validation;

int run(NinePointForm form, const NinePointSolveOptions& base) {
  NinePointSolveOptions options = base;
  options.form = form;
  const bool elim = form == NinePointForm::eliminated;
  std::printf("%s form (%s), seed %llu:\n", elim ? "eliminated" : "standard",
              elim ? "8 unknowns, cognate group of order 6" : "24 unknowns, dyad swap of order 2",
              static_cast<unsigned long long>(options.seed));
  std::fflush(stdout);
  const NinePointSolveResult r = solve_nine_point(options);
  const auto& s = r.monodromy.statistics;
  const NinePointVerification& v = r.verification;
  const double per_solution = v.solutions ? static_cast<double>(s.paths_tracked) / static_cast<double>(v.solutions) : 0;
  std::printf("  status %s, orbits %zu x %d = %zu solutions (expected %zu)\n",
              sixbar::homotopy::to_string(r.monodromy.status), r.monodromy.orbits, r.monodromy.group_order,
              v.solutions, kNinePointSolutions);
  std::printf("  paths %zu, failed %zu, paths/solution %.2f, paths/s %.0f, wall %.2f s\n", s.paths_tracked,
              s.paths_failed, per_solution, r.seconds > 0 ? static_cast<double>(s.paths_tracked) / r.seconds : 0,
              r.seconds);
  std::printf("  checks: relative residual max %.1e as found, %.1e after Newton (largest correction %.1e); "
              "not roots %zu, duplicates %zu, undefined %zu, group images outside the set %zu -> %s\n",
              v.max_residual, v.max_refined_residual, v.max_correction, v.bad_residual, v.duplicates, v.undefined,
              v.not_closed, v.passed() ? "PASS" : "FAIL");
  if (v.closure != v.solutions)
    std::printf("  closing the set under the six maps gives %zu solutions\n", v.closure);
  std::fflush(stdout);
  return v.passed() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  NinePointSolveOptions options;
  options.threads = 2;
  std::string form = "both";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--form" && has_value) {
      form = argv[++i];
    } else if (arg == "--threads" && has_value) {
      options.threads = std::atoi(argv[++i]);
    } else if (arg == "--seed" && has_value) {
      options.seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--budget" && has_value) {
      options.time_budget_seconds = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--form eliminated|standard|both] [--threads N] [--seed S] [--budget SECONDS]\n",
                   argv[0]);
      return 2;
    }
  }
  if (form != "eliminated" && form != "standard" && form != "both") {
    std::fprintf(stderr, "--form: expected eliminated, standard or both, got '%s'\n", form.c_str());
    return 2;
  }
  int failures = 0;
  if (form != "standard") failures += run(NinePointForm::eliminated, options);
  if (form != "eliminated") failures += run(NinePointForm::standard, options);
  return failures == 0 ? 0 : 1;
}

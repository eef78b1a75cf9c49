// `sixbar solve-system FILE`: all isolated solutions of a polynomial system in Bertini's input format,
// from a total-degree start system, or by a parameter homotopy from given start parameters and start
// solutions (issue 3, item 5). Flags and files only; the numerics are in the homotopy library.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "app/flag_checks.h"
#include "homotopy/bertini_parser.h"
#include "homotopy/polynomial_system.h"
#include "homotopy/solve.h"
#include "io/input_error.h"
#include "io/json_file.h"
#include "io/output_folder.h"
#include "io/solutions_file.h"
#include "io/solve_summary_file.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;
using homotopy::Complex;

// The largest system solve-system sets up: 100 variables take about 1.5 s and 280 MB before the first
// path, 200 take 32 s and 3.7 GB (docs/solve-system.md, "Sizes").
constexpr std::size_t kMaxVariables = 100;

struct SolveSystemFlags {
  std::string file;
  std::string out;
  std::string parameters;
  std::string start_parameters;
  std::string start_solutions;
  int threads = 0;
  std::uint64_t seed = 1;
  bool progress = false;
  bool quiet = false;
};

std::string classification(const homotopy::PathResult& r) {
  return r.code == homotopy::PathCode::success ? "nonsingular" : homotopy::to_string(r.code);
}

void run_solve_system(const SolveSystemFlags& flags) {
  homotopy::ParsedSystem parsed = homotopy::parse_bertini_file(flags.file);
  // Checked before the system is compiled: setting up the Jacobian's programs grows as n^3 to n^4 in time
  // and memory (docs/solve-system.md, "Sizes").
  if (parsed.variables.size() > kMaxVariables)
    throw io::InputError(flags.file + ": variable_group: " + std::to_string(parsed.variables.size()) +
                         " variables, more than the " + std::to_string(kMaxVariables) +
                         " solve-system is for (docs/solve-system.md, \"Sizes\")");
  homotopy::PolynomialSystem system(std::move(parsed));
  const int n = system.num_variables(), m = system.num_parameters();
  for (const auto& note : system.parsed().notes) std::fprintf(stderr, "sixbar: note: %s: %s\n", flags.file.c_str(), note.c_str());

  // Target parameters: from --parameters, else the file's defaults.
  std::vector<Complex> target;
  if (!flags.parameters.empty()) {
    if (m == 0) throw io::InputError(flags.file + " declares no parameters, but --parameters was given");
    target = io::read_parameters_text(flags.parameters, m);
  } else if (m > 0) {
    auto defaults = system.default_parameters();
    if (!defaults) {
      std::string missing;
      for (int l = 0; l < m; ++l)
        if (!system.parsed().parameter_defaults[l]) missing += (missing.empty() ? "'" : ", '") + system.parameter_names()[l] + "'";
      throw io::InputError(flags.file + ": parameter " + missing + " has no value: give --parameters FILE (" +
                           std::to_string(m) + " lines \"re im\") or a default such as \"p = 1.5;\" in the file");
    }
    target = *defaults;
  }

  const bool parameter_homotopy = !flags.start_parameters.empty() || !flags.start_solutions.empty();
  std::vector<Complex> start_parameters;
  std::vector<std::vector<Complex>> start_solutions;
  double bezout = 1;
  if (parameter_homotopy) {
    if (flags.start_parameters.empty() || flags.start_solutions.empty())
      throw io::InputError("a parameter homotopy needs both --start-parameters and --start-solutions");
    if (m == 0) throw io::InputError(flags.file + " declares no parameters: a parameter homotopy needs some");
    start_parameters = io::read_parameters_text(flags.start_parameters, m);
    start_solutions = io::read_solutions_text(flags.start_solutions, n);
  } else {
    if (!system.is_polynomial())
      throw io::InputError(flags.file + ": an equation divides by an expression in the variables, so there is no " +
                           "total-degree start system; use a parameter homotopy (--start-parameters, --start-solutions)");
    for (int i = 0; i < n; ++i) {
      const int d = system.degrees()[static_cast<std::size_t>(i)];
      if (d < 1)
        throw io::InputError(flags.file + ": " + system.parsed().functions[static_cast<std::size_t>(i)] +
                             ": is a constant (degree " + std::to_string(d) + "): a square system's every " +
                             "equation needs degree at least 1");
      bezout *= d;
    }
    if (bezout > 1e12)
      throw io::InputError(flags.file + ": the total degree (Bezout number " + std::to_string(bezout) +
                           ") is too large to track every path");
  }

  // Every file is written into the folder's staging area and published only when all are complete: a
  // failed or killed run leaves the files of the previous run, not stubs (io/output_folder.h).
  io::OutputFolder folder(flags.out.empty() ? fs::path("out") / system.name() : fs::path(flags.out));
  const fs::path& out = folder.folder();
  io::SolutionTextWriter finite(folder.file("finite_solutions"), n),
      nonsingular(folder.file("nonsingular_solutions"), n), real(folder.file("real_solutions"), n),
      singular(folder.file("singular_solutions"), n);
  io::SolutionCsvWriter csv(folder.file("solutions.csv"), system.variable_names());
  double max_residual = 0;
  auto sink = [&](const homotopy::Endpoint& e) {
    const homotopy::PathResult& r = e.result;
    csv.add(e.path, classification(r), r.residual, r.condition, r.x.data(), e.is_real, e.duplicate);
    if (r.code == homotopy::PathCode::success && !e.duplicate) {
      finite.add(r.x.data());
      nonsingular.add(r.x.data());
      if (e.is_real) real.add(r.x.data());
      max_residual = std::max(max_residual, r.residual);
    } else if (r.code == homotopy::PathCode::singular) {
      finite.add(r.x.data());
      singular.add(r.x.data());
    }
  };

  homotopy::SolveOptions options;
  options.threads = flags.threads;
  options.seed = flags.seed;
  options.progress = flags.progress;
  homotopy::SolveSummary summary;
  try {
    summary = parameter_homotopy
                  ? homotopy::solve_parameter_homotopy(system, start_parameters, target, start_solutions, options, sink)
                  : homotopy::solve_total_degree(system, target, options, sink);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(flags.file + ": " + e.what());
  }
  finite.close();
  nonsingular.close();
  real.close();
  singular.close();
  csv.close();

  io::write_solve_summary(folder.file("summary.json"),
                          {system.name(), flags.file, system.variable_names(), system.parameter_names(),
                           parameter_homotopy, parameter_homotopy ? std::vector<int>{} : system.degrees(), summary,
                           max_residual, flags.seed, target});
  folder.publish();

  if (flags.quiet) return;
  std::printf("%s: %zu paths (%s) in %.3f s on %d threads, %.0f paths/s\n", system.name().c_str(), summary.paths,
              parameter_homotopy ? "parameter homotopy" : "total degree", summary.seconds, summary.threads,
              summary.seconds > 0 ? static_cast<double>(summary.paths) / summary.seconds : 0.0);
  std::printf("  nonsingular finite %zu (real %zu), max residual %.1e\n", summary.nonsingular_finite, summary.real,
              max_residual);
  std::printf("  singular %zu, at infinity %zu, failed %zu\n", summary.singular, summary.at_infinity, summary.failed);
  std::printf("  wrote %s/{summary.json, solutions.csv, finite_solutions, nonsingular_solutions, real_solutions, "
              "singular_solutions}\n",
              out.string().c_str());
}

const CommandRegistration registration{{
    "solve-system", 50, [](CLI::App& app) {
      auto flags = std::make_shared<SolveSystemFlags>();
      CLI::App* cmd = app.add_subcommand(
          "solve-system",
          "All isolated solutions of a polynomial system in Bertini's input format (docs/solve-system.md)");
      cmd->add_option("FILE", flags->file, "the system: Bertini input file (INPUT ... END;)")
          ->required()
          ->check(non_empty());
      cmd->add_option("--out", flags->out, "output directory (default out/<system name>)")->check(non_empty());
      cmd->add_option("--parameters,--target-parameters", flags->parameters,
                      "values of the system's parameters, one \"re im\" line each (default: the file's)")
          ->check(non_empty());
      cmd->add_option("--start-parameters", flags->start_parameters,
                      "parameter homotopy: the parameters at which the start solutions hold")
          ->check(non_empty());
      cmd->add_option("--start-solutions", flags->start_solutions,
                      "parameter homotopy: start solutions, Bertini-style (count, then \"re im\" per variable)")
          ->check(non_empty());
      cmd->add_option("--threads", flags->threads, "worker threads (0 = all cores)")->check(thread_count());
      cmd->add_option("--seed", flags->seed, "seed of the random gamma (results are identical for a seed)")
          ->check(unsigned_integer());
      cmd->add_flag("--progress", flags->progress, "paths done, rate and ETA on stderr");
      cmd->add_flag("--quiet", flags->quiet, "print nothing on success");
      cmd->callback([flags] { run_solve_system(*flags); });
    }}};

}  // namespace
}  // namespace sixbar::app

// `sixbar solve-system FILE`: all isolated solutions of a polynomial system in Bertini's input format,
// from a total-degree start system, or by a parameter homotopy from given start parameters and start
// solutions (issue 3, item 5). Flags and files only; the numerics are in the homotopy library.
#include <algorithm>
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
  bool deep_endgame = false;
};

std::string classification(const homotopy::PathResult& r) {
  return r.code == homotopy::PathCode::success ? "nonsingular" : homotopy::to_string(r.code);
}


// The parsed system, refused before it is compiled when too large: setting up the Jacobian's programs
// grows as n^3 to n^4 in time and memory (docs/solve-system.md, "Sizes").
homotopy::ParsedSystem parse_system(const std::string& file) {
  homotopy::ParsedSystem parsed = homotopy::parse_bertini_file(file);
  if (parsed.variables.size() > kMaxVariables)
    throw io::InputError(file + ": variable_group: " + std::to_string(parsed.variables.size()) +
                         " variables, more than the " + std::to_string(kMaxVariables) +
                         " solve-system is for (docs/solve-system.md, \"Sizes\")");
  return parsed;
}

// Target parameters: from --parameters, else the file's defaults.
std::vector<Complex> target_parameters(const SolveSystemFlags& flags, const homotopy::PolynomialSystem& system) {
  const int m = system.num_parameters();
  if (!flags.parameters.empty()) {
    if (m == 0) throw io::InputError(flags.file + " declares no parameters, but --parameters was given");
    return io::read_parameters_text(flags.parameters, m);
  }
  if (m == 0) return {};
  auto defaults = system.default_parameters();
  if (!defaults) {
    std::string missing;
    for (int l = 0; l < m; ++l)
      if (!system.parsed().parameter_defaults[l]) missing += (missing.empty() ? "'" : ", '") + system.parameter_names()[l] + "'";
    throw io::InputError(flags.file + ": parameter " + missing + " has no value: give --parameters FILE (" +
                         std::to_string(m) + " lines \"re im\") or a default such as \"p = 1.5;\" in the file");
  }
  return *defaults;
}

// Where the paths start: a parameter homotopy's start pair, or the total-degree start system.
struct StartSystem {
  bool parameter_homotopy = false;
  std::vector<Complex> parameters;
  std::vector<std::vector<Complex>> solutions;
  const char* kind() const { return parameter_homotopy ? "parameter_homotopy" : "total_degree"; }
};

// The total-degree start needs a polynomial system whose every equation has degree 1 or more and a Bezout
// number small enough to track every path.
void check_total_degree(const std::string& file, const homotopy::PolynomialSystem& system) {
  if (!system.is_polynomial())
    throw io::InputError(file + ": an equation divides by an expression in the variables, so there is no " +
                         "total-degree start system; use a parameter homotopy (--start-parameters, --start-solutions)");
  double bezout = 1;
  for (int i = 0; i < system.num_variables(); ++i) {
    const int d = system.degrees()[static_cast<std::size_t>(i)];
    if (d < 1)
      throw io::InputError(file + ": " + system.parsed().functions[static_cast<std::size_t>(i)] +
                           ": is a constant (degree " + std::to_string(d) + "): a square system's every " +
                           "equation needs degree at least 1");
    bezout *= d;
  }
  if (bezout > 1e12)
    throw io::InputError(file + ": the total degree (Bezout number " + std::to_string(bezout) +
                         ") is too large to track every path");
}

StartSystem start_system(const SolveSystemFlags& flags, const homotopy::PolynomialSystem& system) {
  StartSystem start;
  start.parameter_homotopy = !flags.start_parameters.empty() || !flags.start_solutions.empty();
  if (!start.parameter_homotopy) {
    check_total_degree(flags.file, system);
    return start;
  }
  if (flags.start_parameters.empty() || flags.start_solutions.empty())
    throw io::InputError("a parameter homotopy needs both --start-parameters and --start-solutions");
  if (system.num_parameters() == 0)
    throw io::InputError(flags.file + " declares no parameters: a parameter homotopy needs some");
  start.parameters = io::read_parameters_text(flags.start_parameters, system.num_parameters());
  start.solutions = io::read_solutions_text(flags.start_solutions, system.num_variables());
  return start;
}

// The solution files of the output folder, filled in path order by the solver's sink.
struct SolutionFiles {
  SolutionFiles(io::OutputFolder& folder, const homotopy::PolynomialSystem& system)
      : finite(folder.file("finite_solutions"), system.num_variables()),
        nonsingular(folder.file("nonsingular_solutions"), system.num_variables()),
        real(folder.file("real_solutions"), system.num_variables()),
        singular(folder.file("singular_solutions"), system.num_variables()),
        csv(folder.file("solutions.csv"), system.variable_names()) {}

  void add(const homotopy::Endpoint& e) {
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
  }
  void close() {
    finite.close();
    nonsingular.close();
    real.close();
    singular.close();
    csv.close();
  }

  io::SolutionTextWriter finite, nonsingular, real, singular;
  io::SolutionCsvWriter csv;
  double max_residual = 0;
};

double paths_per_second(const homotopy::SolveSummary& summary) {
  return summary.seconds > 0 ? static_cast<double>(summary.paths) / summary.seconds : 0.0;
}

void print_summary(const homotopy::PolynomialSystem& system, const StartSystem& start,
                   const homotopy::SolveSummary& summary, double max_residual, const fs::path& out) {
  std::printf("%s: %zu paths (%s) in %.3f s on %d threads, %.0f paths/s\n", system.name().c_str(), summary.paths,
              start.parameter_homotopy ? "parameter homotopy" : "total degree", summary.seconds, summary.threads,
              paths_per_second(summary));
  std::printf("  nonsingular finite %zu (real %zu), max residual %.1e\n", summary.nonsingular_finite, summary.real,
              max_residual);
  std::printf("  singular %zu, at infinity %zu, failed %zu\n", summary.singular, summary.at_infinity, summary.failed);
  std::printf("  wrote %s/{summary.json, solutions.csv, finite_solutions, nonsingular_solutions, real_solutions, "
              "singular_solutions}\n",
              out.string().c_str());
}

void run_solve_system(const SolveSystemFlags& flags) {
  homotopy::PolynomialSystem system(parse_system(flags.file));
  for (const auto& note : system.parsed().notes) std::fprintf(stderr, "sixbar: note: %s: %s\n", flags.file.c_str(), note.c_str());
  const std::vector<Complex> target = target_parameters(flags, system);
  const StartSystem start = start_system(flags, system);

  // Every file is written into the folder's staging area and published only when all are complete: a
  // failed or killed run leaves the files of the previous run, not stubs (io/output_folder.h).
  io::OutputFolder folder(flags.out.empty() ? fs::path("out") / system.name() : fs::path(flags.out));
  SolutionFiles files(folder, system);
  homotopy::SolveOptions options;
  options.threads = flags.threads;
  options.seed = flags.seed;
  options.progress = flags.progress;
  options.deep_endgame = flags.deep_endgame;
  const auto sink = [&](const homotopy::Endpoint& e) { files.add(e); };
  homotopy::SolveSummary summary;
  try {
    summary = start.parameter_homotopy
                  ? homotopy::solve_parameter_homotopy(system, start.parameters, target, start.solutions, options, sink)
                  : homotopy::solve_total_degree(system, target, options, sink);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(flags.file + ": " + e.what());
  }
  files.close();
  io::write_solve_summary(folder.file("summary.json"),
                          {system.name(), flags.file, system.variable_names(), system.parameter_names(),
                           start.parameter_homotopy, start.parameter_homotopy ? std::vector<int>{} : system.degrees(),
                           summary, files.max_residual, flags.seed, target, flags.deep_endgame});
  folder.publish();
  if (!flags.quiet) print_summary(system, start, summary, files.max_residual, folder.folder());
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
      cmd->add_flag("--deep-endgame", flags->deep_endgame,
                    "total degree: paths at infinity tracked once more down to |t| = 1e-24, for roots of badly scaled "
                    "systems that the homotopy reaches only there (several times slower; docs/solve-system.md)");
      cmd->callback([flags] { run_solve_system(*flags); });
    }}};

}  // namespace
}  // namespace sixbar::app

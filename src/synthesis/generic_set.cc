#include "synthesis/generic_set.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>

#include "concurrency/thread_count.h"
#include "homotopy/set_file.h"
#include "homotopy/solve.h"
#include "io/input_error.h"
#include "io/output_folder.h"
#include "mechanism/newton.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/task_space_system.h"
#include "synthesis/start_pair.h"
#include "mechanism/symmetry.h"

namespace sixbar::synthesis {

using mechanism::kNumUnknowns;
using mechanism::kOrbitSize;
using mechanism::kOrbitValues;

namespace {

constexpr const char* kKind = "generic-solution-set";
// Group images with a larger mechanism::relative_residual are refined by Newton (OrbitExpander).
constexpr double kImageResidual = 1e-10;
constexpr double kRepresentativeResidual = 1e-6;  // ... when the representative's is at most this

const char* kUnknownNames[kNumUnknowns] = {"C", "D", "F", "G", "H", "Cb", "Db", "Fb", "Gb", "Hb"};

std::string parameter_name(int k) {
  static const char* groups[4] = {"Q", "S", "Qb", "Sb"};
  return std::string(groups[k / mechanism::kPositions]) + std::to_string(k % mechanism::kPositions + 1);
}

void write_row(std::FILE* f, const Complex* x, int count) {
  for (int k = 0; k < count; ++k) std::fprintf(f, "%s%.17g,%.17g", k ? "," : "", x[k].real(), x[k].imag());
  std::fputc('\n', f);
}

}  // namespace

homotopy::MonodromyOptions monodromy_options(const GenericSetOptions& options) {
  homotopy::MonodromyOptions mono;
  mono.threads = options.threads;
  mono.seed = options.seed;
  mono.time_budget_seconds = options.budget_seconds;
  mono.target_orbits = options.target_orbits;
  mono.verification_loops = options.verification_loops;
  mono.checkpoint = options.checkpoint;
  mono.checkpoint_seconds = options.checkpoint_seconds;
  mono.progress = options.progress;
  mono.tracker = options.tracker;
  mono.retry_tracker.endgame.finish_condition = options.tracker.endgame.finish_condition;  // a generic target, as above
  mono.nodes = options.nodes;
  mono.edges_per_pair = options.edges_per_pair;
  mono.lockstep = options.lockstep;
  mono.remote = options.remote;
  return mono;
}

MonodromyRunStatistics monodromy_run_statistics(const homotopy::MonodromyResult& result,
                                                const GenericSetOptions& options) {
  const homotopy::MonodromyProgress& r = result.statistics;
  return MonodromyRunStatistics{r.paths_tracked,
                                r.paths_failed,
                                r.seconds,
                                r.paths_per_second,
                                r.orbits_per_node,
                                r.verification_loops_done,
                                r.estimate_returns,
                                concurrency::resolve_threads(options.threads),
                                options.remote ? options.remote->slots() : 0,
                                options.seed};
}

GenericSet compute_generic_set(const GenericSetOptions& options) {
  mechanism::SynthesisSystem system;
  mechanism::StephensonGroupAction group;
  homotopy::MonodromyOptions mono = monodromy_options(options);
  mono.random_parameters = [](std::mt19937_64& rng) { return random_stephenson_parameters(rng); };
  mono.random_start_pair = [](std::mt19937_64& rng, std::vector<Complex>& x, std::vector<Complex>& p) {
    StartPair pair = random_start_pair(rng());
    x = std::move(pair.x);
    p = std::move(pair.parameters);
  };

  homotopy::MonodromyResult result;
  if (options.resume) {
    result = homotopy::solve_monodromy(system, {}, {}, &group, mono, /*resume=*/true);
  } else {
    StartPair start = random_start_pair(options.seed);
    result = homotopy::solve_monodromy(system, start.parameters, {start.x}, &group, mono);
  }
  GenericSet set;
  set.parameters = result.base_parameters;
  set.representatives = result.representatives;
  set.status = generic_set_status(result.status);
  set.estimated_orbits = result.statistics.estimated_orbits;
  set.statistics.monodromy = monodromy_run_statistics(result, options);
  return set;
}

void save_generic_set(const std::filesystem::path& path, const GenericSet& set) {
  homotopy::SetFile file;
  file.header = {{"kind", kKind},
                 {"system", mechanism::SynthesisSystem().name()},
                 {"variables", kNumUnknowns},
                 {"parameters", mechanism::kNumParameters},
                 {"group_order", kOrbitSize},
                 {"orbits", set.orbits()},
                 {"solutions", set.solutions()},
                 {"status", to_string(set.status)},
                 {"parameter_space", set.task_space ? "task_space" : "full"},
                 {"estimated_orbits", set.estimated_orbits},
                 {"statistics", to_json(set.statistics)}};
  file.complex_blocks["parameters"] = set.parameters;
  file.complex_blocks["representatives"] = set.representatives;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  homotopy::write_set_file(path, file);
}

namespace {

// The header's field `name`, of the JSON type `is` checks, or an InputError naming it.
const nlohmann::json& header_field(const nlohmann::json& h, const char* name, bool (nlohmann::json::*is)() const,
                                   const char* expected, const std::string& where) {
  const auto it = h.find(name);
  if (it == h.end()) throw io::InputError(where + "header: missing field '" + name + "'");
  if (!((*it).*is)()) throw io::InputError(where + "header: " + name + ": expected " + expected + ", found " + it->dump());
  return *it;
}

void require_header_count(const nlohmann::json& h, const char* name, std::size_t expected, const std::string& where) {
  const auto& v = header_field(h, name, &nlohmann::json::is_number_unsigned, "an unsigned integer", where);
  if (v.get<std::size_t>() != expected)
    throw io::InputError(where + "header: " + name + ": expected " + std::to_string(expected) + ", found " + v.dump());
}

}  // namespace

GenericSet load_generic_set(const std::filesystem::path& path) {
  return generic_set_from_file(homotopy::read_set_file(path), path.string());  // checksum, blocks, finiteness
}

GenericSet generic_set_from_file(const homotopy::SetFile& file, const std::string& origin) {
  const auto& h = file.header;
  const std::string where = origin + ": ";
  const std::string kind = header_field(h, "kind", &nlohmann::json::is_string, "a string", where).get<std::string>();
  if (kind != kKind) throw io::InputError(where + "not a generic solution set (kind '" + kind + "')");
  const std::string system =
      header_field(h, "system", &nlohmann::json::is_string, "a string", where).get<std::string>();
  if (system != mechanism::SynthesisSystem().name())
    throw io::InputError(where + "solution set of another system ('" + system + "')");
  require_header_count(h, "variables", kNumUnknowns, where);
  require_header_count(h, "parameters", mechanism::kNumParameters, where);
  require_header_count(h, "group_order", kOrbitSize, where);
  GenericSet set;
  auto p = file.complex_blocks.find("parameters");
  auto r = file.complex_blocks.find("representatives");
  if (p == file.complex_blocks.end() || r == file.complex_blocks.end())
    throw io::InputError(where + "missing the block 'parameters' or 'representatives'");
  if (p->second.size() != mechanism::kNumParameters)
    throw io::InputError(where + "block 'parameters': expected 40 values, found " + std::to_string(p->second.size()));
  if (r->second.size() % kNumUnknowns != 0)
    throw io::InputError(where + "block 'representatives': " + std::to_string(r->second.size()) +
                         " values are not whole orbits of 10 unknowns");
  const std::size_t orbits = r->second.size() / kNumUnknowns;
  require_header_count(h, "orbits", orbits, where);
  require_header_count(h, "solutions", kOrbitSize * orbits, where);
  set.parameters = p->second;
  set.representatives = r->second;
  const std::string space = h.contains("parameter_space")
                                ? header_field(h, "parameter_space", &nlohmann::json::is_string, "a string", where)
                                      .get<std::string>()
                                : "full";
  if (space != "full" && space != "task_space") throw io::InputError(where + "header: unknown parameter_space '" + space + "'");
  set.task_space = space == "task_space";
  if (set.task_space && !mechanism::on_task_space(set.parameters))
    throw io::InputError(where + "parameter_space is task_space, but Qb_j Q_j = Sb_j S_j = 1 does not hold");
  const std::string status = header_field(h, "status", &nlohmann::json::is_string, "a string", where).get<std::string>();
  const std::optional<GenericSetStatus> known = parse_generic_set_status(status);
  if (!known) throw io::InputError(where + "header: status: unknown status '" + status + "'");
  set.status = *known;
  if (h.contains("estimated_orbits")) {
    set.estimated_orbits =
        header_field(h, "estimated_orbits", &nlohmann::json::is_number, "a number", where).get<double>();
    if (!(set.estimated_orbits >= 0) || !std::isfinite(set.estimated_orbits))
      throw io::InputError(where + "header: estimated_orbits: not a finite number >= 0");
  }
  if (h.contains("statistics"))
    set.statistics = statistics_from_json(header_field(h, "statistics", &nlohmann::json::is_object, "an object", where));
  return set;
}

OrbitExpander::OrbitExpander(const std::vector<Complex>& parameters)
    : p_dd_(parameters.begin(), parameters.end()) {
  std::copy(parameters.begin(), parameters.end(), p_.begin());
}

double OrbitExpander::residual_of(const Complex* x) const {
  mechanism::Unknowns u;
  std::copy(x, x + kNumUnknowns, u.begin());
  return mechanism::relative_residual(u, p_);
}

bool OrbitExpander::newton_double_double(const Complex* x, Complex* refined) const {
  mechanism::NewtonOptions dd_newton;
  dd_newton.step_tolerance = 1e-28;
  dd_newton.max_iterations = 8;
  homotopy::ComplexDD x_dd[kNumUnknowns];
  for (int j = 0; j < kNumUnknowns; ++j) x_dd[j] = homotopy::ComplexDD(x[j]);
  if (mechanism::newton_refine(system_, p_dd_.data(), x_dd, dd_newton).code != mechanism::NewtonCode::converged)
    return false;
  for (int j = 0; j < kNumUnknowns; ++j) refined[j] = homotopy::to_double(x_dd[j]);
  return true;
}

bool OrbitExpander::rounding_limited(const Complex* x) const {
  Complex refined[kNumUnknowns];
  if (!newton_double_double(x, refined)) return false;
  double distance = 0, scale = 1;
  for (int k = 0; k < kNumUnknowns; ++k) {
    distance = std::max(distance, std::abs(refined[k] - x[k]));
    scale = std::max(scale, std::abs(x[k]));
  }
  return distance <= 4 * std::numeric_limits<double>::epsilon() * scale;
}

int OrbitExpander::expand(const Complex* representative, Complex* out, double* residuals) const {
  if (!group_.orbit(representative, out)) {
    std::copy(representative, representative + kNumUnknowns, out);
    if (residuals) residuals[0] = residual_of(out);
    return 1;
  }
  // Only the images of a representative that solves the system are refined: Newton would carry the
  // images of a wrong point onto true solutions and hide it from an orbit-by-orbit comparison. A
  // representative above the limit that is an exact solution rounded to double solves it.
  const double own = residual_of(representative);
  if (residuals) residuals[0] = own;
  if (!(own <= kRepresentativeResidual) && !(std::isfinite(own) && rounding_limited(representative))) {
    if (residuals)
      for (int k = 1; k < kOrbitSize; ++k) residuals[k] = residual_of(out + kNumUnknowns * k);
    return kOrbitSize;
  }
  Complex refined[kNumUnknowns];
  for (int k = 1; k < kOrbitSize; ++k) {
    Complex* x = out + kNumUnknowns * k;
    const double before = residual_of(x);
    if (residuals) residuals[k] = before;
    if (!(before > kImageResidual) || !newton_double_double(x, refined)) continue;
    const double after = residual_of(refined);  // kept where Newton lowered it
    if (after < before) {
      std::copy(refined, refined + kNumUnknowns, x);
      if (residuals) residuals[k] = after;
    }
  }
  return kOrbitSize;
}

std::vector<Complex> expand_orbits(const GenericSet& set) {
  const OrbitExpander expander(set.parameters);
  std::vector<Complex> out(set.solutions() * kNumUnknowns);
  for (std::size_t i = 0; i < set.orbits(); ++i) expander.expand(&set.representatives[kNumUnknowns * i], &out[kOrbitValues * i]);
  return out;
}

std::filesystem::path cache_directory() {
  namespace fs = std::filesystem;
  if (const char* v = std::getenv("SIXBAR_CACHE_DIR"); v && *v) return v;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "sixbar";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "sixbar";
  return ".sixbar-cache";
}

std::filesystem::path default_generic_set_path() { return cache_directory() / "stephenson2-generic.sxs"; }

std::filesystem::path default_task_space_set_path() { return cache_directory() / "stephenson2-task-space.sxs"; }

void export_generic_set(const GenericSet& set, const std::filesystem::path& dir) {
  io::OutputFolder out(dir);  // all three files or none (io/output_folder.h)
  std::vector<Complex> all = expand_orbits(set);
  // Each file is closed and checked: a full disk is an error, not a truncated export.
  auto write = [&](const char* name, const std::function<void(std::FILE*)>& body) {
    const std::filesystem::path path = out.file(name);
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw io::InputError(out.path(name).string() + ": cannot write file");
    body(f);
    const bool ok = !std::ferror(f);
    if (std::fclose(f) != 0 || !ok) throw io::InputError(out.path(name).string() + ": write failed (disk full?)");
  };
  write("solutions.csv", [&](std::FILE* f) {
    for (int k = 0; k < kNumUnknowns; ++k) std::fprintf(f, "%sre_%s,im_%s", k ? "," : "", kUnknownNames[k], kUnknownNames[k]);
    std::fputc('\n', f);
    for (std::size_t i = 0; i < set.solutions(); ++i) write_row(f, &all[kNumUnknowns * i], kNumUnknowns);
  });
  write("parameters.csv", [&](std::FILE* f) {
    for (int k = 0; k < mechanism::kNumParameters; ++k)
      std::fprintf(f, "%sre_%s,im_%s", k ? "," : "", parameter_name(k).c_str(), parameter_name(k).c_str());
    std::fputc('\n', f);
    write_row(f, set.parameters.data(), mechanism::kNumParameters);
  });
  write("finite_solutions", [&](std::FILE* f) {
    std::fprintf(f, "%zu\n\n", set.solutions());
    for (std::size_t i = 0; i < set.solutions(); ++i) {
      for (int k = 0; k < kNumUnknowns; ++k)
        std::fprintf(f, "%.17e %.17e\n", all[kNumUnknowns * i + k].real(), all[kNumUnknowns * i + k].imag());
      std::fputc('\n', f);
    }
  });
  out.publish();
}

}  // namespace sixbar::synthesis

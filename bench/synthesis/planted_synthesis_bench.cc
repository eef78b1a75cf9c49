// Synthesis from a generic set on planted tasks (issue 5, item 6): draws random planted linkages with a
// fixed seed, synthesizes each task from the set and reports, per case, the path counts, the time, and
// whether the planted linkage is among the physical solutions (with its condition number at the task).
//
// Usage: planted_synthesis_bench SET [--cases N] [--seed S] [--threads T] [--lanes L] [--orbits K] [--node K]
//                                [--only C] [--max-condition X] [--with-preimage] [--keep-singular]
//                                [--check-stall] [--progress] [--route-candidates K] [--tasks-out DIR]
// SET is a generic set (`sixbar generic`) or a monodromy checkpoint (its largest node, or --node K).
// --orbits K uses the set's first K orbits only. --with-preimage adds the planted linkage's own preimage
// at the generic parameters to the set (as tests/synthesis does), so that a miss means a lost path, not
// an incomplete set. With a partial set and no preimage, the fraction found measures the set's coverage.
// --only C synthesizes case C alone (the cases before it are drawn, not synthesized). --max-condition X
// sets the final stretch's TrackerOptions::precision.max_condition (endpoints above it are singular). Each duplicate
// arrival (a finite endpoint on another path's point, before the jump pass) is listed under its case.
// A planted linkage that is not a nonsingular solution of its own task in double precision (its refinement
// there fails, or its condition number exceeds the final tracker's max_condition, 1e14: synthesis
// classifies such an endpoint as singular) is redrawn, and the redraw listed under its case;
// --keep-singular keeps it instead. --check-stall synthesizes each case once more without the final
// trackers' stall test (TrackerOptions::divergence.stall_ratio) and prints the finite and physical solutions it
// then finds: more of them would be endpoints the stall test took for paths to infinity.
// --tasks-out DIR writes each synthesized case's task positions as DIR/case-C.json (`sixbar synthesize`'s
// input) and its planted linkage as DIR/case-C-linkage.json, to repeat a case outside the bench.
// --route-candidates K sets SynthesisOptions::route_candidates (1: each case's own gamma, no pilot); the
// pilot runs before the planted preimage is tracked, along the route it chose, and its seconds count.
// Before the cases and after them a machine reference is printed (reference_milliseconds): a fixed piece of
// the set's first-stretch work on one thread, whose steps do not change, so that the seconds of runs made on
// other days can be compared through it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "homotopy/parameter_homotopy.h"
#include "homotopy/set_file.h"
#include "homotopy/solve.h"
#include "homotopy/tracker.h"
#include "io/linkage_file.h"
#include "support/planting.h"
#include "synthesis/generic_set.h"
#include "support/planted_cases.h"
#include "support/planted_preimage.h"
#include "synthesis/route.h"
#include "synthesis/route_pilot.h"
#include "synthesis/synthesize.h"
#include "synthesis/tracking_space.h"

namespace {

using sixbar::homotopy::Complex;
namespace synthesis = sixbar::synthesis;
namespace mechanism = sixbar::mechanism;
namespace homotopy = sixbar::homotopy;
namespace io = sixbar::io;

synthesis::GenericSet load_set(const std::string& path, int node) {
  homotopy::SetFile file = homotopy::read_set_file(path);
  if (file.header.value("kind", "") != "monodromy-checkpoint") return synthesis::load_generic_set(path);
  // A checkpoint of a run in progress: one node's parameters and representatives.
  synthesis::GenericSet set;
  if (node < 0) {
    std::size_t best = 0;
    for (int k = 0; file.complex_blocks.count("node" + std::to_string(k) + ".solutions"); ++k)
      if (file.complex_blocks["node" + std::to_string(k) + ".solutions"].size() > best)
        best = file.complex_blocks["node" + std::to_string(k) + ".solutions"].size(), node = k;
  }
  const std::string prefix = "node" + std::to_string(node);
  if (!file.complex_blocks.count(prefix + ".solutions")) throw std::runtime_error("no " + prefix + " in " + path);
  set.parameters = file.complex_blocks[prefix + ".parameters"];
  set.representatives = file.complex_blocks[prefix + ".solutions"];
  set.status = synthesis::GenericSetStatus::kBudgetExhausted;  // a run still in progress
  return set;
}

// The machine's speed, to compare the seconds of runs made on other days (the machine's speed has moved by
// up to 48% between sessions, docs/benchmarks.md): milliseconds a path for the first stretch of the set's
// first kReferencePaths orbits toward the first planted task (seed 2024, gamma of seed 1), one tracker on this thread,
// the least of three runs. The steps are fixed by the set, so only the machine moves this figure.
constexpr std::size_t kReferencePaths = 256;

double reference_milliseconds(const synthesis::GenericSet& set) {
  std::mt19937_64 rng(2024);
  const auto planted = mechanism::plant_task(rng);
  const std::size_t paths = std::min<std::size_t>(kReferencePaths, set.orbits());
  if (!planted || paths == 0) return std::numeric_limits<double>::quiet_NaN();  // printed as nan: not measured
  const synthesis::TrackingSpace space(set);
  const synthesis::Route route =
      synthesis::synthesis_route(set, mechanism::task_parameters(planted->tasks), homotopy::gamma_from_seed(1),
                                 synthesis::SynthesisOptions().final_stretch);
  const homotopy::ParameterHomotopy first(space.system(), route.first_stretch.from, route.first_stretch.to,
                                          route.first_stretch.gamma);
  homotopy::Tracker tracker(first, synthesis::kFirstStretchTracker);
  double best = std::numeric_limits<double>::infinity();
  for (int run = 0; run < 3; ++run) {
    const auto started = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < paths; ++i) tracker.track(&set.representatives[mechanism::kNumUnknowns * i]);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    best = std::min(best, 1e3 * seconds / static_cast<double>(paths));
  }
  return best;
}

struct Args {
  std::string set_path, tasks_out;
  int cases = 20, threads = 2, lanes = 4, node = -1, only = -1;
  int route_candidates = synthesis::SynthesisOptions().route_candidates;
  double max_condition = 0;
  std::uint64_t seed = 2024;
  std::size_t orbits = 0;
  bool with_preimage = false, progress = false, keep_singular = false, check_stall = false, lockstep = true;
};

// The arguments after SET; false on an unknown one.
bool parse(int argc, char** argv, Args& a) {
  a.set_path = argv[1];
  for (int i = 2; i < argc; ++i) {
    auto next = [&] {
      if (i + 1 >= argc) throw std::runtime_error(std::string("missing value after ") + argv[i]);
      return std::string(argv[++i]);
    };
    if (!std::strcmp(argv[i], "--cases")) a.cases = std::stoi(next());
    else if (!std::strcmp(argv[i], "--seed")) a.seed = std::stoull(next());
    else if (!std::strcmp(argv[i], "--threads")) a.threads = std::stoi(next());
    else if (!std::strcmp(argv[i], "--lanes")) a.lanes = std::stoi(next());
    else if (!std::strcmp(argv[i], "--orbits")) a.orbits = std::stoull(next());
    else if (!std::strcmp(argv[i], "--node")) a.node = std::stoi(next());
    else if (!std::strcmp(argv[i], "--only")) a.only = std::stoi(next());
    else if (!std::strcmp(argv[i], "--max-condition")) a.max_condition = std::stod(next());
    else if (!std::strcmp(argv[i], "--with-preimage")) a.with_preimage = true;
    else if (!std::strcmp(argv[i], "--keep-singular")) a.keep_singular = true;
    else if (!std::strcmp(argv[i], "--check-stall")) a.check_stall = true;
    else if (!std::strcmp(argv[i], "--progress")) a.progress = true;
    else if (!std::strcmp(argv[i], "--no-lockstep")) a.lockstep = false;
    else if (!std::strcmp(argv[i], "--route-candidates")) a.route_candidates = std::stoi(next());
    else if (!std::strcmp(argv[i], "--tasks-out")) a.tasks_out = next();
    else {
      std::fprintf(stderr, "unknown argument %s\n", argv[i]);
      return false;
    }
  }
  return true;
}

// Case c's planted task, redrawn while the planted linkage is singular at its task (unless --keep-singular;
// also for cases --only skips, so that every case is the same draw either way); the redraws' conditions.
std::optional<mechanism::PlantedTask> draw_case(std::mt19937_64& rng, int c, const synthesis::GenericSet& generic,
                                                bool keep_singular, std::vector<double>& singular_conditions) {
  auto planted = mechanism::plant_task(rng);
  while (planted && !keep_singular) {
    const mechanism::Parameters drawn = mechanism::task_parameters(planted->tasks);
    const homotopy::PathResult at_task =
        synthesis::planted_preimage(drawn, planted->linkage, generic, static_cast<std::uint64_t>(c + 1), false).at_task;
    if (homotopy::is_success(at_task.code)) break;
    singular_conditions.push_back(at_task.condition);
    planted = mechanism::plant_task(rng);
  }
  return planted;
}

void write_case(const std::filesystem::path& dir, int c, const mechanism::PlantedTask& planted) {
  std::filesystem::create_directories(dir);
  const io::TaskList tasks{{planted.tasks.phi.begin(), planted.tasks.phi.end()},
                           {planted.tasks.psi.begin(), planted.tasks.psi.end()}};
  const std::string stem = "case-" + std::to_string(c);
  io::save_tasks_file(dir / (stem + ".json"), tasks);
  const mechanism::Linkage& l = planted.linkage;
  io::save_linkage_file(dir / (stem + "-linkage.json"), io::LinkageJoints{l.C, l.D, l.F, l.G, l.H});
}

struct Totals {
  synthesis::SynthesisSummary summary;
  int found = 0, preimage_failed = 0, synthesized = 0, redrawn = 0;
  long stall_lost = 0;  // finite solutions found only without the stall test (--check-stall)

  void add(const synthesis::SynthesisSummary& s) {
    summary.paths += s.paths;
    summary.finite_nonsingular += s.finite_nonsingular;
    summary.physical += s.physical;
    summary.at_infinity += s.at_infinity;
    summary.singular += s.singular;
    summary.failed += s.failed;
    summary.double_double += s.double_double;
    summary.duplicate_paths += s.duplicate_paths;
    summary.jump_retracked += s.jump_retracked;
    summary.seconds += s.seconds;
  }
};

void print_case(int c, const synthesis::SynthesisResult& result, bool hit, double condition) {
  const auto& s = result.summary;
  std::printf("%4d %8zu %8zu %8zu %8zu %8zu %6zu %6zu %6zu %8zu %8.2f %8.0f  %s (%.1e)\n", c, s.paths,
              s.finite_nonsingular, s.physical, s.at_infinity, s.singular, s.failed, s.jump_retracked,
              s.duplicate_paths, s.double_double, s.seconds, static_cast<double>(s.paths) / s.seconds,
              hit ? "found" : "MISSED", condition);
  std::printf("     pilot %.1f s (candidate %d), first %.1f s (%.1f steps a path, %zu retracked, %zu through a cognate, %zu still colliding), final %.1f s (%.1f steps a path, %zu careful in %.1f s, %zu retried in %.1f s, "
              "%zu jump-retracked in %.1f s, %zu rescued by a cognate in %.1f s, %zu of %zu lost retracked in %.1f s)\n",
              s.seconds_pilot, s.route_candidate, s.seconds_first, static_cast<double>(s.steps_first) / static_cast<double>(s.paths), s.first_retracked, s.first_through_cognates, s.first_colliding, s.seconds_final,
              static_cast<double>(s.steps_final) / static_cast<double>(s.paths), s.final_careful, s.seconds_final_careful,
              s.final_retried, s.seconds_final_retries, s.jump_retracked, s.seconds_final_jumps, s.cognate_rescued, s.seconds_final_cognates,
              s.lost_rescued, s.lost_retracked, s.seconds_final_lost);
  for (const auto& d : result.duplicates)
    std::printf("     duplicate: path %zu on the point of path %zu, distance %.1e, condition %.1e\n", d.path,
                d.other_path, d.distance, d.condition);
}

// Synthesizes one planted case, prints its rows and adds it to the totals.
void run_case(int c, const mechanism::PlantedTask& planted, const synthesis::GenericSet& generic, const Args& a,
              Totals& totals) {
  mechanism::Parameters task = mechanism::task_parameters(planted.tasks);
  synthesis::SynthesisOptions options;
  if (a.max_condition > 0)
    for (homotopy::TrackerOptions* t : options.final_stretch_trackers()) t->precision.max_condition = a.max_condition;
  options.threads = a.threads;
  options.lanes = a.lanes;
  options.seed = static_cast<std::uint64_t>(c + 1);
  options.progress = a.progress;
  options.route_candidates = a.route_candidates;
  options.lockstep = a.lockstep;
  // The route pilot first, so that the planted preimage is tracked along the route synthesis takes.
  const synthesis::RoutePilot pilot = synthesis::pilot_route(task, generic, options);
  options.seed = pilot.seed;
  options.route_candidates = 1;

  // The exact solution of the task as rounded to double, refined in double-double (condition 1e8 to
  // 1e12: the unrounded linkage can be 1e-5 away from it), and its preimage at the generic parameters
  // along the arc that synthesis tracks back (synthesis::planted_preimage).
  const synthesis::PlantedPreimage planted_path =
      synthesis::planted_preimage(task, planted.linkage, generic, options.seed, /*track_preimage=*/a.with_preimage);
  const homotopy::PathResult& exact = planted_path.at_task;
  const mechanism::Linkage target = homotopy::is_success(exact.code) ? planted_path.linkage() : planted.linkage;
  synthesis::GenericSet set = generic;
  if (a.with_preimage) {
    const homotopy::PathResult& pre = planted_path.preimage;
    if (homotopy::is_success(pre.code))
      set.representatives.insert(set.representatives.end(), pre.x.begin(), pre.x.end());
    else
      ++totals.preimage_failed;
  }

  synthesis::SynthesisResult result = synthesis::synthesize(task, set, options);
  result.summary.seconds += pilot.seconds;  // as synthesize reports it when it runs the pilot itself
  result.summary.seconds_pilot = pilot.seconds;
  result.summary.route_candidate = pilot.candidate;
  ++totals.synthesized;
  double best = 1e300, condition = 0;
  for (const auto& s : result.linkages) {
    const double d = mechanism::joint_distance(s.linkage, target);
    if (d < best) best = d, condition = s.condition;
  }
  // 1e-8 for the refined solution; planted linkages whose refinement failed get a looser test.
  const bool hit = best < (homotopy::is_success(exact.code) ? 1e-8 : 1e-5);
  totals.found += hit;
  print_case(c, result, hit, hit ? condition : exact.condition);
  const auto& s = result.summary;
  if (a.check_stall) {
    synthesis::SynthesisOptions unstalled = options;
    for (homotopy::TrackerOptions* t : unstalled.final_stretch_trackers()) t->divergence.stall_ratio = 0;
    const synthesis::SynthesisSummary u = synthesis::synthesize(task, set, unstalled).summary;
    const long more = static_cast<long>(u.finite_nonsingular) - static_cast<long>(s.finite_nonsingular);
    std::printf("     without the stall test: finite %zu (%+ld), physical %zu (%+ld), %.2f s\n", u.finite_nonsingular,
                more, u.physical, static_cast<long>(u.physical) - static_cast<long>(s.physical), u.seconds);
    totals.stall_lost += std::max(0L, more);
  }
  std::fflush(stdout);
  totals.add(s);
}

void print_totals(const Totals& t, const Args& a) {
  const synthesis::SynthesisSummary& total = t.summary;
  std::printf("total %7zu %8zu %8zu %8zu %8zu %6zu %6zu %6zu %8zu %8.2f %8.0f  found %d/%d", total.paths,
              total.finite_nonsingular, total.physical, total.at_infinity, total.singular, total.failed,
              total.jump_retracked, total.duplicate_paths, total.double_double, total.seconds,
              static_cast<double>(total.paths) / total.seconds, t.found, t.synthesized);
  if (a.with_preimage) std::printf(" (preimage not tracked in %d)", t.preimage_failed);
  if (t.redrawn > 0) std::printf(", %d singular planted linkages redrawn", t.redrawn);
  if (a.check_stall) std::printf(", %ld finite solutions found only without the stall test", t.stall_lost);
  std::printf("\nmean %.2f s per case\n", total.seconds / std::max(1, t.synthesized));
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (argc < 2 || !parse(argc, argv, a)) {
    std::fprintf(stderr, "usage: %s SET [--cases N] [--seed S] [--threads T] [--lanes L] [--orbits K] [--node K] "
                         "[--only C] [--max-condition X] [--with-preimage] [--keep-singular] [--check-stall] "
                         "[--progress] [--route-candidates K] [--no-lockstep] [--tasks-out DIR]\n",
                 argv[0]);
    return 2;
  }
  synthesis::GenericSet generic = load_set(a.set_path, a.node);
  if (a.orbits > 0 && a.orbits < generic.orbits()) generic.representatives.resize(mechanism::kNumUnknowns * a.orbits);
  std::printf("set %s: %zu orbits (%s); %d cases, seed %llu, %d threads%s\n", a.set_path.c_str(), generic.orbits(),
              to_string(generic.status), a.cases, static_cast<unsigned long long>(a.seed), a.threads,
              a.with_preimage ? ", planted preimage added" : "");
  const double reference_start = reference_milliseconds(generic);
  std::printf("machine reference: %.3f ms a path (first stretch of %zu orbits, one thread)\n", reference_start,
              std::min<std::size_t>(kReferencePaths, generic.orbits()));
  std::printf("%4s %8s %8s %8s %8s %8s %6s %6s %6s %8s %8s %8s  %s\n", "case", "paths", "finite", "physical",
              "infinity", "singular", "failed", "jump", "dup", "dd", "seconds", "paths/s", "planted (condition)");
  std::mt19937_64 rng(a.seed);
  Totals totals;
  for (int c = 0; c < a.cases; ++c) {
    std::vector<double> singular_conditions;
    const auto planted = draw_case(rng, c, generic, a.keep_singular, singular_conditions);
    if (!planted) {
      std::printf("%4d  no planted linkage drawn\n", c);
      continue;
    }
    if (a.only >= 0 && c != a.only) continue;
    for (double k : singular_conditions)
      std::printf("%4d  planted linkage singular at its task (condition %.1e): redrawn\n", c, k);
    totals.redrawn += static_cast<int>(singular_conditions.size());
    if (!a.tasks_out.empty()) write_case(a.tasks_out, c, *planted);
    run_case(c, *planted, generic, a, totals);
  }
  print_totals(totals, a);
  std::printf("machine reference: %.3f ms a path at the start, %.3f at the end\n", reference_start,
              reference_milliseconds(generic));
  return 0;
}

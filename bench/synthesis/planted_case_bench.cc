// Synthesis of planted cases given as files (issue 27): linkages planted by any implementation, with the
// task positions they generate, so that a case outside the project's own planting can be replayed, and a
// miss followed back to the path that lost it.
//
// Usage: planted_case_bench SET CASES.jsonl [--threads T] [--seed S] [--only K] [--exact-only]
// --exact-only prints, per case, the exact solution of the task as rounded to double (the planted linkage
// refined there in double-double) and its distance from the planted linkage, without synthesizing.
// Each line of CASES.jsonl: {"linkage": {"C": [re, im], ..., "H": [re, im]}, "phi": [11], "psi": [11]}
// (the files of `sixbar analyze` and `sixbar synthesize`, joined). Per case it prints the path counts, found
// or MISSED, the nearest physical solution to the planted linkage's orbit, every duplicate arrival, and for
// a miss the planted solution's preimage at the set's parameters (its path), tracked back along the
// route synthesis took, and what became of that path.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "homotopy/deflated_newton.h"
#include "homotopy/solution_store.h"
#include "io/linkage_file.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/task_positions.h"
#include "synthesis/generic_set.h"
#include "support/planted_cases.h"
#include "support/planted_preimage.h"
#include "synthesis/route_pilot.h"
#include "synthesis/synthesize.h"

namespace {

namespace synthesis = sixbar::synthesis;
namespace mechanism = sixbar::mechanism;
namespace homotopy = sixbar::homotopy;
namespace io = sixbar::io;
using homotopy::Complex;

using mechanism::joint_distance;


// The nearest physical solution to any physical member of the planted solution's orbit.
double nearest_to_orbit(const synthesis::SynthesisResult& result, const mechanism::Unknowns& planted) {
  double best = 1e300;
  for (const mechanism::Unknowns& member : mechanism::orbit(planted)) {
    if (!mechanism::is_physical(member, 1e-6)) continue;
    const mechanism::Linkage l = mechanism::linkage_from_unknowns(member);
    for (const auto& s : result.linkages) best = std::min(best, joint_distance(s.linkage, l));
  }
  return best;
}

// Which representative of the set holds `x` in its orbit (npos: none).
std::size_t orbit_holding(const synthesis::GenericSet& set, const std::vector<Complex>& x) {
  homotopy::SolutionStore store(10, 1e-6);
  for (const mechanism::Unknowns& m : mechanism::orbit([&] {
         mechanism::Unknowns u;
         std::copy_n(x.begin(), 10, u.begin());
         return u;
       }()))
    store.insert(m.data());
  for (std::size_t i = 0; i < set.orbits(); ++i)
    if (store.find(&set.representatives[10 * i]) != homotopy::SolutionStore::npos) return i;
  return homotopy::SolutionStore::npos;
}

void follow_back(const synthesis::SynthesisResult& result, const synthesis::GenericSet& set,
                 const synthesis::PlantedPreimage& path) {
  if (!homotopy::is_success(path.preimage.code)) {
    std::printf("     preimage: tracking back failed (%s)\n", homotopy::to_string(path.preimage.code));
    return;
  }
  const std::size_t p = orbit_holding(set, path.preimage.x);
  if (p == homotopy::SolutionStore::npos) {
    std::printf("     preimage: not an orbit of the set (the track back jumped, or the set lacks it)\n");
    return;
  }
  std::printf("     preimage: the orbit of path %zu\n", p);
  for (const auto& d : result.duplicates)
    if (d.path == p || d.other_path == p)
      std::printf("     path %zu is in a duplicate arrival: %zu on %zu, distance %.1e, condition %.1e\n", p, d.path,
                  d.other_path, d.distance, d.condition);
  for (const auto& s : result.linkages)
    if (s.path == p)
      std::printf("     path %zu ended at a physical linkage %.1e from the planted one (condition %.1e)\n", p,
                  joint_distance(s.linkage, path.linkage()), s.condition);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SET CASES.jsonl [--threads T] [--seed S] [--only K]\n", argv[0]);
    return 2;
  }
  int threads = 2, only = -1;
  bool exact_only = false;
  std::uint64_t seed = 1;
  for (int i = 3; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--threads") && has_value) threads = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && has_value) seed = std::stoull(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && has_value) only = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--exact-only")) exact_only = true;
    else {
      std::fprintf(stderr, "unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  const synthesis::GenericSet set = synthesis::load_generic_set(argv[1]);
  const std::vector<mechanism::PlantedCase> cases = mechanism::read_planted_cases(argv[2]);
  std::printf("set %s: %zu orbits; %zu cases, seed %llu, %d threads\n", argv[1], set.orbits(), cases.size(),
              static_cast<unsigned long long>(seed), threads);
  std::fflush(stdout);
  std::printf("%4s %9s %8s %6s %6s %6s %5s %6s %8s %8s  %s\n", "case", "finite", "physical", "inf", "sing", "failed",
              "dup", "rescue", "dd", "seconds", "planted (condition, nearest)");
  int found = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    if (only >= 0 && static_cast<int>(c) != only) continue;
    const mechanism::Parameters task = mechanism::task_parameters(cases[c].tasks);
    synthesis::SynthesisOptions options;
    options.threads = threads;
    options.seed = seed;
    // The route first, so that the planted solution is followed back along the arc synthesis takes.
    const synthesis::RoutePilot pilot = synthesis::pilot_route(task, set, options);
    options.seed = pilot.seed;
    options.route_candidates = 1;
    const synthesis::PlantedPreimage exact = synthesis::planted_preimage(task, cases[c].linkage, set, options.seed, false);
    const mechanism::Unknowns planted =
        homotopy::is_success(exact.at_task.code) ? exact.linkage().unknowns() : cases[c].linkage.unknowns();
    if (exact_only) {
      const mechanism::Linkage e = mechanism::linkage_from_unknowns(planted);
      std::printf("%4zu  exact solution %s, condition %.1e, %.1e from the planted linkage: C %.15g %.15g D %.15g %.15g "
                  "F %.15g %.15g G %.15g %.15g H %.15g %.15g\n",
                  c, homotopy::to_string(exact.at_task.code), exact.at_task.condition, joint_distance(e, cases[c].linkage),
                  e.C.real(), e.C.imag(), e.D.real(), e.D.imag(), e.F.real(), e.F.imag(), e.G.real(), e.G.imag(),
                  e.H.real(), e.H.imag());
      // A second root next to it would make the pair a near-double one: deflated Newton looks for it.
      const mechanism::SynthesisSystem system;
      const auto twin = homotopy::deflated_root_near(system, std::vector<Complex>(task.begin(), task.end()),
                                                     {std::vector<Complex>(planted.begin(), planted.end())});
      if (twin) {
        mechanism::Unknowns u;
        std::copy_n(twin->begin(), 10, u.begin());
        std::printf("      a second root next to it, %.1e away%s\n",
                    joint_distance(mechanism::linkage_from_unknowns(u), e),
                    mechanism::is_physical(u, 1e-6) ? " (physical)" : " (not physical)");
      } else {
        std::printf("      no second root next to it (deflated Newton from 8 starts at 1e-3 and 1e-2)\n");
      }
      continue;
    }
    const synthesis::SynthesisResult result = synthesis::synthesize(task, set, options);
    const double nearest = nearest_to_orbit(result, planted);
    const bool hit = nearest < 1e-8;
    found += hit;
    const auto& s = result.summary;
    std::printf("%4zu %9zu %8zu %6zu %6zu %6zu %5zu %6zu %8zu %8.1f  %s (%.1e, %.1e)\n", c, s.finite_nonsingular,
                s.physical, s.at_infinity, s.singular, s.failed, s.duplicate_paths, s.cognate_rescued, s.double_double,
                s.seconds + pilot.seconds, hit ? "found" : "MISSED", exact.at_task.condition, nearest);
    std::printf("     %zu duplicates retracked, %zu twins found by deflation, %zu orbits found through %zu members\n",
                s.jump_retracked, s.twins_found, s.jumps_found_through_members, s.jump_members_tracked);
    for (const auto& d : result.duplicates)
      std::printf("     duplicate: path %zu on the point of path %zu, distance %.1e, condition %.1e\n", d.path,
                  d.other_path, d.distance, d.condition);
    if (!hit) follow_back(result, set, synthesis::planted_preimage(task, cases[c].linkage, set, options.seed, true));
    std::fflush(stdout);
  }
  std::printf("found %d of %zu\n", found, only >= 0 ? std::size_t{1} : cases.size());
  return 0;
}

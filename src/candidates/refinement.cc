#include "candidates/refinement.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mechanism/newton.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/task_positions.h"

namespace sixbar::candidates {

namespace {

constexpr int kN = mechanism::kTaskPositions;

// The spec with crank angle j (1..10) moved by `delta` (or phi_start when j = 0), the positions back on
// the target. Empty optional-like flag through `ok` when the angles would no longer increase within a turn.
bool moved_spec(const TaskSpec& spec, int j, double delta, TaskSpec* out) {
  TaskSelection s;
  s.spacing = Spacing::explicit_list;
  s.phi.assign(spec.tasks.phi.begin(), spec.tasks.phi.end());
  s.phi_start = spec.phi_start;
  if (j == 0) s.phi_start += delta;
  else s.phi[static_cast<std::size_t>(j)] += delta;
  if (!s.validate().empty()) return false;
  *out = choose_task_positions(spec.joint, spec.target, s);
  return true;
}

// Better: a tier at least as good, and a smaller structural error over the turn.
bool improves(const CandidateMetrics& candidate, const CandidateMetrics& current, const RankingOptions& ranking) {
  if (!candidate.analysed || !candidate.crank_fully_rotates) return false;
  if (tier_of(candidate, ranking) > tier_of(current, ranking)) return false;
  if (candidate.k < current.k) return false;
  return candidate.structural_error < current.structural_error * (1 - 1e-6);
}

}  // namespace

std::string RefinementOptions::validate() const {
  if (max_rounds < 0 || max_rounds > 1000) return "refinement rounds must lie in [0, 1000]";
  if (!(initial_step > 0 && initial_step < 1)) return "the refinement's initial step must lie in (0, 1) rad";
  if (!(min_step > 0 && min_step <= initial_step)) return "the refinement's minimum step must lie in (0, initial step]";
  if (substeps < 1 || substeps > 100) return "continuation substeps must lie in [1, 100]";
  return ranking.validate();
}

bool follow_linkage(const mechanism::Linkage& linkage, const mechanism::TaskPositions& from,
                    const mechanism::TaskPositions& to, int substeps, mechanism::Linkage* out) {
  const mechanism::SynthesisSystem system;
  mechanism::Unknowns x = linkage.unknowns();
  for (int s = 1; s <= substeps; ++s) {
    const double t = static_cast<double>(s) / substeps;
    mechanism::TaskPositions mid;
    for (int j = 0; j < kN; ++j) {
      mid.phi[j] = (1 - t) * from.phi[j] + t * to.phi[j];
      mid.psi[j] = (1 - t) * from.psi[j] + t * to.psi[j];
    }
    const mechanism::Parameters p = mechanism::task_parameters(mid);
    const auto r = mechanism::newton_refine(system, p.data(), x.data());
    if (r.code != mechanism::NewtonCode::converged) return false;
  }
  if (!mechanism::is_physical(x, 1e-8)) return false;
  if (!(mechanism::relative_residual(x, mechanism::task_parameters(to)) <= 1e-9)) return false;
  *out = mechanism::linkage_from_unknowns(x);
  return mechanism::degeneracy(*out).empty();
}

RefinementResult refine_generator(const mechanism::Linkage& linkage, const TaskSpec& spec,
                                  const RefinementOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  RefinementResult r;
  r.linkage = linkage;
  r.spec = spec;
  r.before = r.after = analyze_candidate(linkage, spec, options.analysis);
  double step = options.initial_step;
  for (int round = 0; round < options.max_rounds && step >= options.min_step; ++round) {
    bool moved = false;
    for (int j = 0; j < kN; ++j) {
      for (const double delta : {step, -step}) {
        TaskSpec trial_spec;
        mechanism::Linkage trial;
        if (!moved_spec(r.spec, j, delta, &trial_spec)) continue;
        ++r.moves_tried;
        // A move of phi_start shifts every position: follow from the old positions to the new ones.
        if (!follow_linkage(r.linkage, r.spec.tasks, trial_spec.tasks, options.substeps, &trial)) continue;
        const CandidateMetrics m = analyze_candidate(trial, trial_spec, options.analysis);
        if (!improves(m, r.after, options.ranking)) continue;
        r.linkage = trial;
        r.spec = trial_spec;
        r.after = m;
        ++r.moves_kept;
        moved = true;
        break;
      }
    }
    if (!moved) step /= 2;
  }
  return r;
}

}  // namespace sixbar::candidates

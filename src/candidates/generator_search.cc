#include "candidates/generator_search.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>

#include "mechanism/task_positions.h"

namespace sixbar::candidates {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

bool meets(const CandidateMetrics& m, const SearchOptions& o) {
  return tier_of(m, o.evaluation.ranking) == Tier::usable && m.structural_error <= o.tolerance;
}

void add_trial(SearchResult& result, TaskSetTrial trial, const Evaluation& e) {
  const std::size_t index = result.trials.size();
  const std::size_t first = result.pool.size();
  for (std::size_t i = 0; i < e.set.candidates.size(); ++i) result.pool.push_back({e.set.candidates[i], e.metrics[i], index});
  if (!e.ranked.empty()) trial.best = first + e.ranked.front();
  result.trials.push_back(std::move(trial));
}

void log_line(const SearchOptions& o, const char* format, auto... args) {
  if (!o.log) return;
  char line[400];
  std::snprintf(line, sizeof line, format, args...);
  o.log(line);
}

// Among refined generators whose errors are within this factor of the smallest, the one with the smallest
// link-length ratio is chosen: a few per cent of error is worth less than a buildable linkage.
constexpr double kRatioPreferenceSlack = 1.2;

// Refines the best-ranked candidates that turn fully (one per triple) and chooses among them by error and
// link-length ratio; the rank-order choice stands when no refinement got below its error.
void choose_refined(SearchResult& result, const SearchOptions& o, ChosenGenerator& chosen) {
  std::vector<std::pair<std::size_t, int>> triples;  // (trial, triple) already refined
  std::vector<std::pair<std::size_t, RefinedGenerator>> refined;  // (pool index, refinement) that improved
  RefinementOptions ro = o.refinement;
  ro.threads = o.threads;
  ro.min_transmission_margin = std::max(ro.min_transmission_margin, o.evaluation.ranking.min_transmission_margin);
  for (std::size_t r : result.ranked) {
    if (int(triples.size()) >= o.refine_candidates) break;
    const PooledCandidate& p = result.pool[r];
    if (tier_of(p.metrics, o.evaluation.ranking) > Tier::fully_rotating) continue;
    const std::pair<std::size_t, int> triple{p.trial, p.candidate.triple};
    if (std::find(triples.begin(), triples.end(), triple) != triples.end()) continue;
    triples.push_back(triple);
    RefinedGenerator g = refine_generator(p.candidate.linkage, result.trials[p.trial].spec, ro);
    log_line(o, "refined candidate %zu of %d: structural error %.4g -> %.4g rad, link-length ratio %.3g, %d steps",
             triples.size(), o.refine_candidates, g.before.structural_error, g.after.structural_error,
             g.after.link_length_ratio, g.iterations);
    if (g.improved()) refined.emplace_back(r, std::move(g));
  }
  double least = chosen.metrics.structural_error;
  for (const auto& [r, g] : refined) least = std::min(least, g.after.structural_error);
  const std::pair<std::size_t, RefinedGenerator>* pick = nullptr;
  for (const auto& entry : refined)
    if (entry.second.after.structural_error <= kRatioPreferenceSlack * least &&
        (!pick || entry.second.after.link_length_ratio < pick->second.after.link_length_ratio))
      pick = &entry;
  if (!pick || !(pick->second.after.structural_error < chosen.metrics.structural_error)) return;
  const PooledCandidate& p = result.pool[pick->first];
  chosen = {chosen.joint, p.candidate.linkage, result.trials[p.trial].spec, p.metrics, pick->second, false};
}

}  // namespace

std::string choice_signature(const SearchOptions& o) {
  const RefinementOptions& r = o.refinement;
  char text[200];
  std::snprintf(text, sizeof text, "r%d margin %.17g refine %d %d %d %d %.17g %.17g", kChoiceRevision,
                o.evaluation.ranking.min_transmission_margin, o.refine_candidates, r.samples,
                r.reweightings, r.max_iterations, r.min_transmission_margin, r.max_link_length_ratio_growth);
  return text;
}

std::string SearchOptions::validate() const {
  if (sets < 1 || sets > 1000) return "--sets must lie in [1, 1000]";
  if (!(budget_seconds > 0 && budget_seconds < 1e7)) return "--budget must be positive and below 1e7 s";
  if (!(tolerance > 0 && tolerance < std::numbers::pi)) return "--tolerance must lie in (0, pi) rad";
  if (threads < 0) return "--threads must be 0 (all cores) or more";
  if (refine_candidates < 0 || refine_candidates > 1000) return "--refine must lie in [0, 1000]";
  if (const std::string why = refinement.validate(); !why.empty()) return why;
  return evaluation.validate();
}

TaskSelection search_selection(int index, std::uint64_t seed) {
  TaskSelection s;
  s.spacing = index % 2 == 0 ? Spacing::equal : Spacing::arclength;
  if (index >= 2) {
    std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(index));
    s.phi_start = std::uniform_real_distribution<double>(0, 2 * std::numbers::pi)(rng);
  }
  return s;
}

Synthesizer generic_set_synthesizer(const synthesis::GenericSet& generic, const synthesis::SynthesisOptions& options) {
  return [&generic, options](const mechanism::TaskPositions& tasks) {
    return synthesis::synthesize(mechanism::task_parameters(tasks), generic, options);
  };
}

SearchResult search_generator(trajectory::Joint joint, const trajectory::FourierSeries& f, const Synthesizer& synthesize,
                              const SearchOptions& options) {
  if (const std::string why = options.validate(); !why.empty()) throw std::invalid_argument(why);
  const auto start = Clock::now();
  SearchResult result;
  EvaluationOptions evaluation = options.evaluation;
  evaluation.batch.threads = options.threads;
  for (int i = 0; i < options.sets; ++i) {
    if (i > 0 && since(start) > options.budget_seconds) break;
    TaskSetTrial trial;
    trial.selection = search_selection(i, options.seed);
    trial.spec = choose_task_positions(joint, f, trial.selection);
    log_line(options, "set %d of %d: %s spacing from phi_start %.4f", i + 1, options.sets,
             spacing_name(trial.selection.spacing), trial.selection.phi_start);
    const synthesis::SynthesisResult synthesized = synthesize(trial.spec.tasks);
    std::vector<mechanism::Linkage> physical;
    for (const auto& s : synthesized.linkages) physical.push_back(s.linkage);
    Evaluation e = evaluate_candidates(physical, trial.spec, evaluation);
    e.table4.synthesis_seconds = synthesized.summary.seconds;
    trial.table4 = e.table4;
    trial.synthesis = synthesized.summary;
    const bool hit = !e.ranked.empty() && meets(e.best_metrics(), options);
    // The sets left at the mean time a set took so far, within the budget.
    const double elapsed = since(start), remaining = options.sets - i - 1;
    const double eta = hit ? 0 : std::min(remaining * elapsed / (i + 1), std::max(0.0, options.budget_seconds - elapsed));
    log_line(options, "set %d: %zu linkages, %zu candidates, best k = %d, structural error %.4g rad (%.1f s; ETA "
             "%.0f s)", i + 1, physical.size(), e.set.candidates.size(), e.ranked.empty() ? 0 : e.best_metrics().k,
             e.ranked.empty() ? std::numbers::pi : e.best_metrics().structural_error, elapsed, eta);
    add_trial(result, std::move(trial), e);
    if (hit) break;
  }
  std::vector<CandidateMetrics> metrics;
  for (const auto& p : result.pool) metrics.push_back(p.metrics);
  result.ranked = rank_candidates(metrics, options.evaluation.ranking);
  if (!result.ranked.empty()) {
    const PooledCandidate& best = result.pool[result.ranked.front()];
    ChosenGenerator chosen{joint, best.candidate.linkage, result.trials[best.trial].spec, best.metrics, {}, false};
    if (options.refine_candidates > 0) choose_refined(result, options, chosen);
    chosen.meets_target = chosen.refined ? chosen.refined->after.structural_error <= options.tolerance
                                         : meets(chosen.metrics, options);
    result.chosen = chosen;
  }
  result.seconds = since(start);
  return result;
}

}  // namespace sixbar::candidates

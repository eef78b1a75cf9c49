#include "synthesis/verify_generic_set.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "homotopy/linear_solver.h"
#include "homotopy/solution_store.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"

namespace sixbar::synthesis {
namespace {

constexpr int kN = mechanism::kNumUnknowns;
constexpr std::size_t kMaxExamples = 10;

// homotopy::SolutionStore's equality: max_k |a_k - b_k| <= tolerance * max(1, |a|_inf, |b|_inf).
bool same_point(const Complex* a, const Complex* b, double tolerance) {
  double scale = 1.0;
  for (int k = 0; k < kN; ++k) scale = std::max({scale, std::abs(a[k]), std::abs(b[k])});
  for (int k = 0; k < kN; ++k)
    if (!(std::abs(a[k] - b[k]) <= tolerance * scale)) return false;
  return true;
}

// The condition number the tracker reports (homotopy::PathResult::condition): ||J^-1||_1 max(1, ||J||_1).
class ConditionNumber {
 public:
  explicit ConditionNumber(const mechanism::SynthesisSystem& system) : system_(system), lu_(kN) {}

  double operator()(const Complex* x, const Complex* p) {
    system_.evaluate(x, p, f_, j_, nullptr);
    double norm_j = 0;
    for (int k = 0; k < kN; ++k) {
      double sum = 0;
      for (int i = 0; i < kN; ++i) sum += std::abs(j_[i + kN * k]);
      norm_j = std::max(norm_j, sum);
    }
    if (!std::isfinite(norm_j) || !lu_.factor(j_)) return std::numeric_limits<double>::infinity();
    double norm_inv = 0;
    for (int k = 0; k < kN; ++k) {
      Complex column[kN] = {};
      column[k] = 1.0;
      lu_.solve(column);
      double sum = 0;
      for (int i = 0; i < kN; ++i) sum += std::abs(column[i]);
      norm_inv = std::max(norm_inv, sum);
    }
    const double condition = std::max(1.0, norm_j) * norm_inv;
    return std::isfinite(condition) ? condition : std::numeric_limits<double>::infinity();
  }

 private:
  const mechanism::SynthesisSystem& system_;
  homotopy::DenseLU<Complex> lu_;
  Complex f_[kN], j_[kN * kN];
};

// The stored expanded solutions of `set`, with the orbit each came from; a member equal to an earlier
// stored point (at `tolerance`) is not stored again and is reported through `repeat(orbit, member,
// owner)`, owner being the orbit of the earlier point. Degenerate orbits store their representative only.
template <class Repeat>
void store_orbits(const GenericSet& set, homotopy::SolutionStore& store, std::vector<std::size_t>& owner,
                  Repeat repeat) {
  const OrbitExpander expander(set.parameters);
  Complex members[mechanism::kOrbitValues];
  store.reserve(set.solutions());
  owner.reserve(set.solutions());
  for (std::size_t i = 0; i < set.orbits(); ++i) {
    const int count = expander.expand(&set.representatives[kN * i], members);
    for (int m = 0; m < count; ++m) {
      auto [index, inserted] = store.insert(members + kN * m);
      if (inserted)
        owner.push_back(i);
      else
        repeat(i, m, owner[index]);
    }
  }
}

// Orbits of `queried` none of whose members is in `store`.
std::vector<std::size_t> unmatched_orbits(const GenericSet& queried, const homotopy::SolutionStore& store) {
  const OrbitExpander expander(queried.parameters);
  Complex members[mechanism::kOrbitValues];
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < queried.orbits(); ++i) {
    const int count = expander.expand(&queried.representatives[kN * i], members);
    bool found = false;
    for (int m = 0; m < count && !found; ++m) found = store.find(members + kN * m) != homotopy::SolutionStore::npos;
    if (!found) out.push_back(i);
  }
  return out;
}

}  // namespace

std::vector<std::string> GenericSetVerification::failures() const {
  std::vector<std::string> out;
  if (residuals_above_tolerance > 0) out.push_back("residual");
  if (degenerate_orbits > 0 || orbits_with_repeated_members > 0) out.push_back("orbits");
  if (duplicate_orbits > 0) out.push_back("duplicates");
  return out;
}

GenericSetVerification verify_generic_set(const GenericSet& set, const VerifyOptions& options) {
  GenericSetVerification v;
  v.orbits = set.orbits();
  v.solutions = set.solutions();
  const mechanism::SynthesisSystem system;
  const OrbitExpander expander(set.parameters);
  ConditionNumber condition(system);

  // Residuals, conditions and the orbits' own members, orbit by orbit (nothing of size 6N is kept but
  // the store below).
  Complex members[mechanism::kOrbitValues];
  double residuals[mechanism::kOrbitSize];
  for (std::size_t i = 0; i < set.orbits(); ++i) {
    const int count = expander.expand(&set.representatives[kN * i], members, residuals);
    if (count != mechanism::kOrbitSize) ++v.degenerate_orbits;
    for (int m = 0; m < count; ++m) {
      const std::size_t index = mechanism::kOrbitSize * i + static_cast<std::size_t>(m);
      mechanism::Unknowns x;
      std::copy(members + kN * m, members + kN * (m + 1), x.begin());
      double r = residuals[m];
      if (!std::isfinite(r)) r = std::numeric_limits<double>::infinity();
      if (!(r <= options.residual_tolerance)) {
        if (std::isfinite(r) && expander.rounding_limited(x.data()))
          ++v.residuals_rounding_limited;
        else
          ++v.residuals_above_tolerance;
      }
      if (r > v.max_residual || index == 0) v.max_residual = r, v.worst_residual_solution = index;
      if (options.conditions) {
        const double c = condition(x.data(), set.parameters.data());
        if (c > v.max_condition || index == 0) v.max_condition = c, v.worst_condition_solution = index;
      }
    }
    bool distinct = true;
    for (int a = 0; a < count && distinct; ++a)
      for (int b = a + 1; b < count && distinct; ++b)
        distinct = !same_point(members + kN * a, members + kN * b, options.duplicate_tolerance);
    if (!distinct) ++v.orbits_with_repeated_members;
  }

  // Distinctness of all 6N solutions: a repeat of a point of another orbit marks this orbit a duplicate
  // (repeats inside one orbit were counted above).
  homotopy::SolutionStore store(kN, options.duplicate_tolerance);
  std::vector<std::size_t> owner;
  std::size_t last_duplicate = static_cast<std::size_t>(-1);
  store_orbits(set, store, owner, [&](std::size_t orbit, int, std::size_t earlier) {
    if (earlier == orbit) return;
    ++v.duplicate_solutions;
    if (last_duplicate == orbit) return;
    last_duplicate = orbit;
    ++v.duplicate_orbits;
    if (v.duplicate_orbit_examples.size() < kMaxExamples) v.duplicate_orbit_examples.push_back(orbit);
  });
  return v;
}

GenericSetComparison compare_generic_sets(const GenericSet& first, const GenericSet& second, double tolerance,
                                          double parameter_tolerance) {
  GenericSetComparison c;
  if (first.parameters.size() != second.parameters.size()) {
    c.parameter_difference = std::numeric_limits<double>::infinity();
    return c;
  }
  for (std::size_t k = 0; k < first.parameters.size(); ++k) {
    double d = std::abs(first.parameters[k] - second.parameters[k]) / std::max(1.0, std::abs(first.parameters[k]));
    if (!std::isfinite(d)) d = std::numeric_limits<double>::infinity();
    c.parameter_difference = std::max(c.parameter_difference, d);
  }
  c.same_parameters = c.parameter_difference <= parameter_tolerance;
  if (!c.same_parameters) return c;
  // One store at a time (the full set's expansion is 0.6 GB).
  auto one_way = [&](const GenericSet& stored, const GenericSet& queried) {
    homotopy::SolutionStore store(kN, tolerance);
    std::vector<std::size_t> owner;
    store_orbits(stored, store, owner, [](std::size_t, int, std::size_t) {});
    return unmatched_orbits(queried, store);
  };
  c.only_in_first = one_way(second, first);
  c.only_in_second = one_way(first, second);
  return c;
}

}  // namespace sixbar::synthesis

#include "homotopy/polynomial_system.h"

#include <cmath>
#include <random>

#include "homotopy/expanded_polynomial.h"
#include "io/input_error.h"

namespace sixbar::homotopy {

namespace {

// Programs for f; f, jx; f, jp; f, jx, jp. Segment 0 is f, 1 is jx, 2 is jp (column-major n x n, n x m).
void compile(ExpressionGraph& graph, const std::vector<int>& roots, int n, int m, StraightLineProgram* programs) {
  std::vector<std::vector<int>> jacobian = graph.differentiate(roots, n, m);
  for (int variant = 0; variant < 4; ++variant) {
    std::vector<StraightLineProgram::Output> outputs;
    for (int i = 0; i < n; ++i) outputs.push_back({roots[i], 0, i});
    if (variant & 1)
      for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i) outputs.push_back({jacobian[i][k], 1, i + n * k});
    if (variant & 2)
      for (int l = 0; l < m; ++l)
        for (int i = 0; i < n; ++i) outputs.push_back({jacobian[i][n + l], 2, i + n * l});
    programs[variant] = StraightLineProgram(graph, n, m, outputs);
  }
}

}  // namespace

PolynomialSystem::PolynomialSystem(ParsedSystem parsed) : parsed_(std::move(parsed)) {
  const int n = num_variables(), m = num_parameters();
  const std::vector<int>& roots = parsed_.function_roots;

  // Polynomial only when no equation divides by an expression in x.
  bool polynomial = true;
  for (int r : roots) polynomial = polynomial && parsed_.graph.structural_degree(r) >= 0;
  std::optional<std::vector<SparsePolynomial>> expanded;
  if (polynomial) expanded = expand_symbolic(parsed_.graph, roots, n, m);
  // A coefficient that overflows once expanded ((1e200*x)^2) would track to a wrong "0 residual".
  if (expanded)
    for (int i = 0; i < n; ++i)
      for (const auto& [monomial, c] : (*expanded)[i])
        if (!std::isfinite(double(c.re)) || !std::isfinite(double(c.im)))
          throw io::InputError(parsed_.origin + ": " + parsed_.functions[i] +
                               ": a coefficient of its expanded form overflows a double (it is not finite)");

  if (expanded && m == 0) {
    term_magnitudes_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      for (const auto& [monomial, c] : (*expanded)[i]) {
        const double a = std::hypot(double(c.re), double(c.im));
        if (a > 0) term_magnitudes_[i].emplace_back(monomial, std::log10(a));
      }
  }

  // Degrees: from the expansion (exact, cancellations included); else with generic numbers (fixed seed)
  // substituted for the parameters, the degree of almost every parameter value; else the structural bound.
  if (polynomial) {
    std::optional<std::vector<SparsePolynomial>> numeric;
    if (!expanded) {
      std::mt19937_64 rng(20261213);
      std::normal_distribution<double> normal;
      std::vector<ComplexDD> generic;
      for (int l = 0; l < m; ++l) generic.emplace_back(DD(normal(rng)), DD(normal(rng)));
      numeric = expand(parsed_.graph, roots, n, generic);
    }
    for (int i = 0; i < n; ++i) {
      int d = expanded  ? total_degree((*expanded)[i], n)
              : numeric ? total_degree((*numeric)[i], n)
                        : parsed_.graph.structural_degree(roots[i]);
      degrees_.push_back(std::max(d, 0));
    }
  }

  // Two candidate programs: the expressions as written (best for factored forms such as products of
  // sums) and the expanded monomials (best where the input repeats terms, as katsura's does). Keep the
  // one with fewer instructions for f and dF/dx, the tracker's most frequent call.
  compile(parsed_.graph, roots, n, m, programs_);
  if (expanded) {
    ExpressionGraph graph;
    std::vector<int> expanded_roots = build_expanded(*expanded, n, graph);
    StraightLineProgram candidate[4];
    compile(graph, expanded_roots, n, m, candidate);
    if (candidate[1].num_instructions() < programs_[1].num_instructions()) {
      for (int v = 0; v < 4; ++v) programs_[v] = std::move(candidate[v]);
      expanded_form_ = true;
    }
  }
  for (const auto& program : programs_) max_registers_ = std::max(max_registers_, program.num_registers());
}

PolynomialSystem PolynomialSystem::from_file(const std::filesystem::path& path) {
  return PolynomialSystem(parse_bertini_file(path));
}

std::optional<std::vector<Complex>> PolynomialSystem::default_parameters() const {
  std::vector<Complex> p;
  for (const auto& d : parsed_.parameter_defaults) {
    if (!d) return std::nullopt;
    p.push_back(static_cast<Complex>(*d));
  }
  return p;
}

namespace {
// One scratch buffer per thread and scalar type, shared by all systems; it only ever grows.
template <class S>
S* thread_scratch(int size) {
  thread_local std::vector<S> scratch;
  if (static_cast<int>(scratch.size()) < size) scratch.resize(size);
  return scratch.data();
}
}  // namespace

template <class S>
void PolynomialSystem::evaluate_impl(const S* x, const S* p, S* f, S* jx, S* jp) const {
  S* segments[3] = {f, jx, jp};
  program(jx != nullptr, jp != nullptr && num_parameters() > 0).run(x, p, segments, thread_scratch<S>(max_registers_));
}

void PolynomialSystem::evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const {
  evaluate_impl(x, p, f, jx, jp);
}

void PolynomialSystem::evaluate(const ComplexDD* x, const ComplexDD* p, ComplexDD* f, ComplexDD* jx,
                                ComplexDD* jp) const {
  evaluate_impl(x, p, f, jx, jp);
}

}  // namespace sixbar::homotopy

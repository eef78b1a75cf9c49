#include "homotopy/polynomial_system.h"

#include <random>

#include "homotopy/expanded_polynomial.h"

namespace sixbar::homotopy {

PolynomialSystem::PolynomialSystem(ParsedSystem parsed) : parsed_(std::move(parsed)) {
  const int n = num_variables(), m = num_parameters();
  ExpressionGraph& graph = parsed_.graph;
  const std::vector<int>& roots = parsed_.function_roots;
  std::vector<std::vector<int>> jacobian = graph.differentiate(roots, n, m);

  // Programs for f; f, jx; f, jp; f, jx, jp. Segment 0 is f, 1 is jx, 2 is jp (column-major n x n, n x m).
  for (int variant = 0; variant < 4; ++variant) {
    std::vector<StraightLineProgram::Output> outputs;
    for (int i = 0; i < n; ++i) outputs.push_back({roots[i], 0, i});
    if (variant & 1)
      for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i) outputs.push_back({jacobian[i][k], 1, i + n * k});
    if (variant & 2)
      for (int l = 0; l < m; ++l)
        for (int i = 0; i < n; ++i) outputs.push_back({jacobian[i][n + l], 2, i + n * l});
    programs_[variant] = StraightLineProgram(graph, n, m, outputs);
    max_registers_ = std::max(max_registers_, programs_[variant].num_registers());
  }

  // Degrees: polynomial only when no equation divides by an expression in x. Generic parameters (fixed
  // seed) so that the degree is the one of almost every parameter value.
  bool polynomial = true;
  for (int r : roots) polynomial = polynomial && graph.structural_degree(r) >= 0;
  if (polynomial) {
    std::mt19937_64 rng(20261213);
    std::normal_distribution<double> normal;
    std::vector<ComplexDD> generic;
    for (int l = 0; l < m; ++l) generic.emplace_back(DD(normal(rng)), DD(normal(rng)));
    auto expanded = expand(graph, roots, n, generic);
    for (int i = 0; i < n; ++i) {
      int d = expanded ? total_degree((*expanded)[i]) : graph.structural_degree(roots[i]);
      degrees_.push_back(std::max(d, 0));
    }
  }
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

#include "homotopy/expanded_polynomial.h"

#include <cmath>
#include <cstdio>

namespace sixbar::homotopy {
namespace {

double magnitude(const ComplexDD& z) { return std::abs(z.re.hi) + std::abs(z.im.hi); }

// Sum or difference with cancellation to rounding treated as an exact zero.
void accumulate(SparsePolynomial& into, const Monomial& m, const ComplexDD& c) {
  auto [it, inserted] = into.emplace(m, c);
  if (inserted) return;
  double scale = magnitude(it->second) + magnitude(c);
  it->second = it->second + c;
  if (magnitude(it->second) <= 1e-26 * scale) into.erase(it);
}

SparsePolynomial product(const SparsePolynomial& a, const SparsePolynomial& b) {
  SparsePolynomial out;
  Monomial m;
  for (const auto& [ma, ca] : a)
    for (const auto& [mb, cb] : b) {
      m = ma;
      for (std::size_t k = 0; k < m.size(); ++k) m[k] += mb[k];
      accumulate(out, m, ca * cb);
    }
  return out;
}

}  // namespace

namespace {

// parameters == nullptr: symbolic parameters, exponents num_variables + l.
std::optional<std::vector<SparsePolynomial>> expand_impl(const ExpressionGraph& graph, const std::vector<int>& roots,
                                                         int num_variables, int num_parameters,
                                                         const std::vector<ComplexDD>* parameters,
                                                         std::size_t max_terms) {
  int limit = 0;
  for (int r : roots) limit = std::max(limit, r + 1);
  std::vector<char> needed(limit, 0);
  for (int r : roots) needed[r] = 1;
  for (int id = limit - 1; id >= 0; --id) {
    if (!needed[id]) continue;
    const ExprNode& n = graph.node(id);
    if (n.a >= 0) needed[n.a] = 1;
    if (n.b >= 0 && n.kind != ExprKind::pow) needed[n.b] = 1;
  }
  const Monomial one(num_variables + (parameters ? 0 : num_parameters), 0);
  std::vector<SparsePolynomial> value(limit);
  for (int id = 0; id < limit; ++id) {
    if (!needed[id]) continue;
    const ExprNode& n = graph.node(id);
    SparsePolynomial& v = value[id];
    switch (n.kind) {
      case ExprKind::constant:
        if (magnitude(n.value) != 0) v.emplace(one, n.value);
        break;
      case ExprKind::variable: {
        Monomial m = one;
        m[n.index] = 1;
        v.emplace(m, ComplexDD(1.0));
        break;
      }
      case ExprKind::parameter:
        if (parameters) {
          v.emplace(one, parameters->at(n.index));
        } else {
          Monomial m = one;
          m[num_variables + n.index] = 1;
          v.emplace(m, ComplexDD(1.0));
        }
        break;
      case ExprKind::add:
      case ExprKind::sub:
        v = value[n.a];
        for (const auto& [m, c] : value[n.b]) accumulate(v, m, n.kind == ExprKind::add ? c : -c);
        break;
      case ExprKind::mul: v = product(value[n.a], value[n.b]); break;
      case ExprKind::neg:
        v = value[n.a];
        for (auto& [m, c] : v) c = -c;
        break;
      case ExprKind::pow: {
        SparsePolynomial r = value[n.a];
        for (int k = 1; k < n.exponent && r.size() <= max_terms; ++k) r = product(r, value[n.a]);
        v = std::move(r);
        break;
      }
      case ExprKind::div: {
        const SparsePolynomial& d = value[n.b];
        if (d.size() != 1 || d.begin()->first != one) return std::nullopt;  // not a polynomial in x
        ComplexDD inverse = ComplexDD(1.0) / d.begin()->second;
        v = value[n.a];
        for (auto& [m, c] : v) c = c * inverse;
        break;
      }
    }
    if (v.size() > max_terms) return std::nullopt;
  }
  std::vector<SparsePolynomial> out;
  for (int r : roots) out.push_back(value[r]);
  return out;
}

}  // namespace

std::optional<std::vector<SparsePolynomial>> expand(const ExpressionGraph& graph, const std::vector<int>& roots,
                                                    int num_variables, const std::vector<ComplexDD>& parameters,
                                                    std::size_t max_terms) {
  return expand_impl(graph, roots, num_variables, static_cast<int>(parameters.size()), &parameters, max_terms);
}

std::optional<std::vector<SparsePolynomial>> expand_symbolic(const ExpressionGraph& graph,
                                                             const std::vector<int>& roots, int num_variables,
                                                             int num_parameters, std::size_t max_terms) {
  return expand_impl(graph, roots, num_variables, num_parameters, nullptr, max_terms);
}

int total_degree(const SparsePolynomial& polynomial, int num_variables) {
  int degree = -1;
  for (const auto& [m, c] : polynomial) {
    int d = 0;
    int count = num_variables < 0 ? static_cast<int>(m.size()) : num_variables;
    for (int k = 0; k < count; ++k) d += m[k];
    degree = std::max(degree, d);
  }
  return degree;
}

std::vector<int> build_expanded(const std::vector<SparsePolynomial>& polynomials, int num_variables,
                                ExpressionGraph& graph) {
  // Each term as ((c * x_a^i) * x_b^j) ...: the coefficient first, so the derivative of a term with
  // respect to its last factor's variable is the term's prefix, an existing node (measured: fewer
  // instructions for f and dF/dx than sharing the monomials first).
  std::vector<int> roots;
  for (const SparsePolynomial& p : polynomials) {
    int sum = graph.constant(0.0);
    for (const auto& [m, c] : p) {
      int term = graph.constant(c);
      for (std::size_t k = 0; k < m.size(); ++k) {
        if (m[k] == 0) continue;
        int k_int = static_cast<int>(k);
        int factor = k_int < num_variables ? graph.variable(k_int) : graph.parameter(k_int - num_variables);
        term = graph.mul(term, graph.pow(factor, m[k]));
      }
      sum = graph.add(sum, term);
    }
    roots.push_back(sum);
  }
  return roots;
}

std::string to_phc_text(const SparsePolynomial& polynomial, const std::vector<std::string>& names) {
  std::string out;
  char buf[96];
  for (const auto& [m, c] : polynomial) {
    const double re = double(c.re), im = double(c.im);
    if (im == 0) {
      std::snprintf(buf, sizeof buf, " %c %.17e", re < 0 ? '-' : '+', std::abs(re));
    } else {
      std::snprintf(buf, sizeof buf, " + (%.17e %+.17e*i)", re, im);
    }
    out += buf;
    for (std::size_t k = 0; k < m.size(); ++k) {
      if (m[k] == 0) continue;
      out += '*';
      out += names[k];
      if (m[k] > 1) {
        out += '^';
        out += std::to_string(m[k]);
      }
    }
  }
  if (out.empty()) out = " 0";
  out += ';';
  return out;
}

}  // namespace sixbar::homotopy

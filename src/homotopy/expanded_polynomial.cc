#include "homotopy/expanded_polynomial.h"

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

std::optional<std::vector<SparsePolynomial>> expand(const ExpressionGraph& graph, const std::vector<int>& roots,
                                                    int num_variables, const std::vector<ComplexDD>& parameters,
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
  const Monomial one(num_variables, 0);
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
      case ExprKind::parameter: v.emplace(one, parameters.at(n.index)); break;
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

int total_degree(const SparsePolynomial& polynomial) {
  int degree = -1;
  for (const auto& [m, c] : polynomial) {
    int d = 0;
    for (int e : m) d += e;
    degree = std::max(degree, d);
  }
  return degree;
}

std::string to_phc_text(const SparsePolynomial& polynomial, const std::vector<std::string>& names) {
  std::string out;
  char buf[96];
  for (const auto& [m, c] : polynomial) {
    std::snprintf(buf, sizeof buf, " + (%.17e %+.17e*i)", double(c.re), double(c.im));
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

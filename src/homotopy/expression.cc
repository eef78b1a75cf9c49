#include "homotopy/expression.h"

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <utility>

namespace sixbar::homotopy {
namespace {

// Complex double-double a^n for n >= 0 by repeated squaring.
ComplexDD power(ComplexDD a, int n) {
  ComplexDD r(1.0);
  while (n > 0) {
    if (n & 1) r = r * a;
    a = a * a;
    n >>= 1;
  }
  return r;
}

bool is_zero(const ComplexDD& z) { return z.re.hi == 0 && z.im.hi == 0; }

}  // namespace

std::size_t ExpressionGraph::KeyHash::operator()(const Key& k) const {
  std::size_t h = static_cast<std::size_t>(k.kind);
  auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
  mix(std::hash<int>{}(k.a));
  mix(std::hash<int>{}(k.b));
  mix(std::hash<int>{}(k.index));
  mix(std::hash<int>{}(k.exponent));
  mix(std::hash<double>{}(k.re_hi));
  mix(std::hash<double>{}(k.re_lo));
  mix(std::hash<double>{}(k.im_hi));
  mix(std::hash<double>{}(k.im_lo));
  return h;
}

int ExpressionGraph::intern(const ExprNode& n) {
  // + 0.0 turns -0.0 into 0.0, so equal keys hash equally.
  Key key{n.kind,         n.a,           n.b,           n.index, n.exponent, n.value.re.hi + 0.0,
          n.value.re.lo + 0.0, n.value.im.hi + 0.0, n.value.im.lo + 0.0};
  auto it = index_.find(key);
  if (it != index_.end()) return it->second;
  int id = size();
  nodes_.push_back(n);
  std::uint8_t flags = 0;
  int degree = 0;
  switch (n.kind) {
    case ExprKind::constant: break;
    case ExprKind::variable: flags = kVariableFlag, degree = 1; break;
    case ExprKind::parameter: flags = kParameterFlag; break;
    case ExprKind::add:
    case ExprKind::sub:
      flags = flags_[n.a] | flags_[n.b];
      degree = (degree_[n.a] < 0 || degree_[n.b] < 0) ? -1 : std::max(degree_[n.a], degree_[n.b]);
      break;
    case ExprKind::mul:
      flags = flags_[n.a] | flags_[n.b];
      degree = (degree_[n.a] < 0 || degree_[n.b] < 0) ? -1 : degree_[n.a] + degree_[n.b];
      break;
    case ExprKind::div:
      flags = flags_[n.a] | flags_[n.b];
      degree = (degree_[n.a] < 0 || (flags_[n.b] & kVariableFlag)) ? -1 : degree_[n.a];
      break;
    case ExprKind::neg:
      flags = flags_[n.a];
      degree = degree_[n.a];
      break;
    case ExprKind::pow:
      flags = flags_[n.a];
      degree = degree_[n.a] < 0 ? -1 : degree_[n.a] * n.exponent;
      break;
  }
  flags_.push_back(flags);
  degree_.push_back(degree);
  index_.emplace(key, id);
  return id;
}

bool ExpressionGraph::is_constant_value(int id, double value) const {
  const ExprNode& n = nodes_[id];
  return n.kind == ExprKind::constant && n.value.re.hi == value && n.value.re.lo == 0 &&
         n.value.im.hi == 0 && n.value.im.lo == 0;
}

int ExpressionGraph::structural_degree(int id) const { return degree_[id]; }

int ExpressionGraph::constant(const ComplexDD& value) {
  ExprNode n;
  n.value = value;
  return intern(n);
}

int ExpressionGraph::variable(int index) {
  ExprNode n;
  n.kind = ExprKind::variable;
  n.index = index;
  return intern(n);
}

int ExpressionGraph::parameter(int index) {
  ExprNode n;
  n.kind = ExprKind::parameter;
  n.index = index;
  return intern(n);
}

int ExpressionGraph::add(int a, int b) {
  if (is_constant(a) && is_constant(b)) return constant(nodes_[a].value + nodes_[b].value);
  if (is_constant_value(a, 0)) return b;
  if (is_constant_value(b, 0)) return a;
  if (nodes_[b].kind == ExprKind::neg) return sub(a, nodes_[b].a);
  if (nodes_[a].kind == ExprKind::neg) return sub(b, nodes_[a].a);
  if (a > b) std::swap(a, b);  // commutative: one node for a+b and b+a
  ExprNode n;
  n.kind = ExprKind::add;
  n.a = a;
  n.b = b;
  return intern(n);
}

int ExpressionGraph::sub(int a, int b) {
  if (is_constant(a) && is_constant(b)) return constant(nodes_[a].value - nodes_[b].value);
  if (is_constant_value(b, 0)) return a;
  if (is_constant_value(a, 0)) return neg(b);
  if (a == b) return constant(0.0);
  if (nodes_[b].kind == ExprKind::neg) return add(a, nodes_[b].a);
  ExprNode n;
  n.kind = ExprKind::sub;
  n.a = a;
  n.b = b;
  return intern(n);
}

int ExpressionGraph::mul(int a, int b) {
  if (is_constant(a) && is_constant(b)) return constant(nodes_[a].value * nodes_[b].value);
  if (is_constant_value(a, 0) || is_constant_value(b, 0)) return constant(0.0);
  if (is_constant_value(a, 1)) return b;
  if (is_constant_value(b, 1)) return a;
  if (is_constant_value(a, -1)) return neg(b);
  if (is_constant_value(b, -1)) return neg(a);
  if (a == b) return pow(a, 2);
  if (a > b) std::swap(a, b);
  ExprNode n;
  n.kind = ExprKind::mul;
  n.a = a;
  n.b = b;
  return intern(n);
}

int ExpressionGraph::div(int a, int b) {
  if (is_constant(b) && is_zero(nodes_[b].value)) return -1;
  if (is_constant(a) && is_constant(b)) return constant(nodes_[a].value / nodes_[b].value);
  if (is_constant_value(a, 0)) return constant(0.0);
  if (is_constant_value(b, 1)) return a;
  if (is_constant(b)) return mul(a, constant(ComplexDD(1.0) / nodes_[b].value));  // x/c = x*(1/c)
  ExprNode n;
  n.kind = ExprKind::div;
  n.a = a;
  n.b = b;
  return intern(n);
}

int ExpressionGraph::neg(int a) {
  if (is_constant(a)) return constant(-nodes_[a].value);
  if (nodes_[a].kind == ExprKind::neg) return nodes_[a].a;
  ExprNode n;
  n.kind = ExprKind::neg;
  n.a = a;
  return intern(n);
}

int ExpressionGraph::pow(int a, int exponent) {
  if (exponent < 0) {
    int p = pow(a, -exponent);
    return div(constant(1.0), p);
  }
  if (exponent == 0) return constant(1.0);
  if (exponent == 1) return a;
  if (is_constant(a)) return constant(power(nodes_[a].value, exponent));
  if (nodes_[a].kind == ExprKind::pow) return pow(nodes_[a].a, nodes_[a].exponent * exponent);
  ExprNode n;
  n.kind = ExprKind::pow;
  n.a = a;
  n.exponent = exponent;
  return intern(n);
}

std::vector<std::vector<int>> ExpressionGraph::differentiate(const std::vector<int>& roots,
                                                             int num_variables, int num_parameters) {
  const int num_independents = num_variables + num_parameters;
  int limit = 0;
  for (int r : roots) limit = std::max(limit, r + 1);
  // Which nodes the roots reach: only those need derivatives.
  std::vector<char> needed(limit, 0);
  for (int r : roots) needed[r] = 1;
  for (int id = limit - 1; id >= 0; --id) {
    if (!needed[id]) continue;
    const ExprNode& n = nodes_[id];
    if (n.a >= 0) needed[n.a] = 1;
    if (n.b >= 0 && n.kind != ExprKind::pow) needed[n.b] = 1;
  }
  using Sparse = std::vector<std::pair<int, int>>;  // (independent, derivative node), sorted
  std::vector<Sparse> d(limit);
  // Combines two sparse gradients entry by entry: op(da_j or -1, db_j or -1).
  auto merge = [](const Sparse& x, const Sparse& y, auto&& op) {
    Sparse out;
    std::size_t i = 0, k = 0;
    while (i < x.size() || k < y.size()) {
      int jx = i < x.size() ? x[i].first : INT32_MAX;
      int jy = k < y.size() ? y[k].first : INT32_MAX;
      int j = std::min(jx, jy);
      int dx = jx == j ? x[i++].second : -1;
      int dy = jy == j ? y[k++].second : -1;
      int r = op(dx, dy);
      if (r >= 0) out.emplace_back(j, r);
    }
    return out;
  };
  for (int id = 0; id < limit; ++id) {
    if (!needed[id]) continue;
    const ExprNode n = nodes_[id];  // copy: the graph grows below
    switch (n.kind) {
      case ExprKind::constant: break;
      case ExprKind::variable: d[id] = {{n.index, constant(1.0)}}; break;
      case ExprKind::parameter: d[id] = {{num_variables + n.index, constant(1.0)}}; break;
      case ExprKind::add:
        d[id] = merge(d[n.a], d[n.b], [&](int x, int y) { return x < 0 ? y : y < 0 ? x : add(x, y); });
        break;
      case ExprKind::sub:
        d[id] = merge(d[n.a], d[n.b], [&](int x, int y) { return x < 0 ? neg(y) : y < 0 ? x : sub(x, y); });
        break;
      case ExprKind::mul:  // d(ab) = da b + a db
        d[id] = merge(d[n.a], d[n.b], [&](int x, int y) {
          int l = x < 0 ? -1 : mul(x, n.b);
          int r = y < 0 ? -1 : mul(n.a, y);
          return l < 0 ? r : r < 0 ? l : add(l, r);
        });
        break;
      case ExprKind::div:  // d(a/b) = (da - (a/b) db) / b
        d[id] = merge(d[n.a], d[n.b], [&](int x, int y) {
          int r = y < 0 ? -1 : mul(id, y);
          int top = x < 0 ? neg(r) : r < 0 ? x : sub(x, r);
          return div(top, n.b);
        });
        break;
      case ExprKind::neg:
        for (auto [j, dj] : d[n.a]) d[id].emplace_back(j, neg(dj));
        break;
      case ExprKind::pow: {  // d(a^k) = k a^(k-1) da
        int factor = mul(constant(static_cast<double>(n.exponent)), pow(n.a, n.exponent - 1));
        for (auto [j, dj] : d[n.a]) d[id].emplace_back(j, mul(factor, dj));
        break;
      }
    }
    // Simplification can fold a derivative to the constant zero: drop it, it is structural.
    Sparse& s = d[id];
    s.erase(std::remove_if(s.begin(), s.end(), [&](const auto& e) { return is_constant_value(e.second, 0); }),
            s.end());
  }
  std::vector<std::vector<int>> result(roots.size(), std::vector<int>(num_independents, -1));
  for (std::size_t r = 0; r < roots.size(); ++r)
    for (auto [j, dj] : d[roots[r]]) result[r][j] = dj;
  return result;
}

}  // namespace sixbar::homotopy

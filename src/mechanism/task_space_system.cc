#include "mechanism/task_space_system.h"

#include <cmath>
#include <stdexcept>

#include "mechanism/stephenson_lanes.h"

namespace sixbar::mechanism {
namespace {

using homotopy::ComplexDD;
constexpr int kU = kTaskSpaceDimension;

// Per-thread scratch: evaluate must not allocate, and one system serves every tracker thread.
template <class S>
S* scratch(std::size_t size) {
  thread_local std::vector<S> buffer;
  if (buffer.size() < size) buffer.resize(size);
  return buffer.data();
}

void check_size(const std::vector<Complex>& v, const char* what) {
  if (v.size() != static_cast<std::size_t>(kNumParameters))
    throw std::invalid_argument(std::string(what) + ": expected 40 parameters, got " + std::to_string(v.size()));
}

// p = [u, (1 + e) / u] and, per k, inv_k = 1 / u_k.
template <class S>
void to_parameters(const S* w, S* p, S* inv) {
  const S one(1.0);
  for (int k = 0; k < kU; ++k) {
    inv[k] = one / w[k];
    p[k] = w[k];
    p[kU + k] = (one + w[kU + k]) * inv[k];
  }
}

// The lanes of SynthesisSystem's evaluation filled from the task-space coordinates w directly, a group of u_k
// at a time: Qb = (1 + eQ) / Q, and in direction dw (when not null), dQb = (deQ - Qb dQ) / Q (the same
// for S); in double or double-double.
template <class S, class Groups>
void task_space_lanes(const S* w, const S* dw, Groups& groups) {
  constexpr int last = kPositions - 1;
  for_each_group(groups, [&](auto& P, int k) {
    using L = std::decay_t<decltype(P.Q)>;
    const L one(1.0);
    P.Q = load_lanes<L>(w, k, last);
    P.S = load_lanes<L>(w + kPositions, k, last);
    const L invQ = homotopy::reciprocal(P.Q), invS = homotopy::reciprocal(P.S);
    P.Qb = (one + load_lanes<L>(w + kU, k, last)) * invQ;
    P.Sb = (one + load_lanes<L>(w + kU + kPositions, k, last)) * invS;
    if (dw) {
      P.dQ = load_lanes<L>(dw, k, last);
      P.dS = load_lanes<L>(dw + kPositions, k, last);
      P.dQb = (load_lanes<L>(dw + kU, k, last) - P.Qb * P.dQ) * invQ;
      P.dSb = (load_lanes<L>(dw + kU + kPositions, k, last) - P.Sb * P.dS) * invS;
    }
  });
}

}  // namespace

std::vector<Complex> task_space_coordinates(const std::vector<Complex>& p) {
  check_size(p, "task_space_coordinates");
  std::vector<Complex> w(kNumParameters);
  for (int k = 0; k < kU; ++k) {
    if (p[k] == Complex(0.0)) throw std::invalid_argument("task_space_coordinates: a zero rotation parameter");
    w[k] = p[k];
    w[kU + k] = static_cast<Complex>(ComplexDD(p[kU + k]) * ComplexDD(p[k]) - ComplexDD(1.0));
  }
  return w;
}

std::vector<Complex> from_task_space_coordinates(const std::vector<Complex>& w) {
  check_size(w, "from_task_space_coordinates");
  std::vector<Complex> p(kNumParameters), inv(kU);
  to_parameters(w.data(), p.data(), inv.data());
  return p;
}

std::vector<Complex> embed_task_space(const Complex* u) {
  std::vector<Complex> p(kNumParameters);
  for (int k = 0; k < kU; ++k) {
    p[k] = u[k];
    p[kU + k] = 1.0 / u[k];
  }
  return p;
}

bool on_task_space(const std::vector<Complex>& p, double tolerance) {
  if (p.size() != static_cast<std::size_t>(kNumParameters)) return false;
  for (int k = 0; k < kU; ++k)
    if (!(std::abs(p[kU + k] * p[k] - 1.0) <= tolerance)) return false;
  return true;
}

template <class S>
void TaskSpaceSystem::evaluate_impl(const S* x, const S* w, S* f, S* jx, S* jp) const {
  S* p = scratch<S>(kNumParameters + kU + (jp ? kNumUnknowns * kNumParameters : 0));
  S* inv = p + kNumParameters;
  to_parameters(w, p, inv);
  S* jfull = jp ? inv + kU : nullptr;
  full_.evaluate(x, p, f, jx, jfull);
  if (!jp) return;
  for (int k = 0; k < kU; ++k) {
    const S du = -(p[kU + k] * inv[k]);  // d pb / du
    for (int i = 0; i < kNumUnknowns; ++i) {
      const S dpb = jfull[i + kNumUnknowns * (kU + k)];
      jp[i + kNumUnknowns * k] = jfull[i + kNumUnknowns * k] + dpb * du;
      jp[i + kNumUnknowns * (kU + k)] = dpb * inv[k];
    }
  }
}

void TaskSpaceSystem::evaluate(const Complex* x, const Complex* w, Complex* f, Complex* jx, Complex* jp) const {
  evaluate_impl(x, w, f, jx, jp);
}
void TaskSpaceSystem::evaluate(const ComplexDD* x, const ComplexDD* w, ComplexDD* f, ComplexDD* jx,
                               ComplexDD* jp) const {
  evaluate_impl(x, w, f, jx, jp);
}
void TaskSpaceSystem::evaluate_directional(const Complex* x, const Complex* w, const Complex* dw, Complex* f,
                                           Complex* jx, Complex* fdp) const {
  PositionGroups groups;
  task_space_lanes(w, fdp ? dw : nullptr, groups);
  evaluate_stephenson_lanes(x, groups, f, jx, fdp);
}
void TaskSpaceSystem::evaluate_on_line(const homotopy::ComplexLanes<4>* x, const Complex* a, const Complex* d,
                                       const homotopy::ComplexLanes<4>& tau, homotopy::ComplexLanes<4>* f,
                                       homotopy::ComplexLanes<4>* jx, homotopy::ComplexLanes<4>* fd) const {
  using L = homotopy::ComplexLanes<8>;
  const L T = join_lanes(tau, tau), one(1.0);
  PairLanes groups[kPairGroups];
  for (int g = 0; g < kPairGroups; ++g) {
    // w_j = a_j + tau d_j at positions k and k + 1, for the four points.
    const int k = 2 * g;
    auto at = [&](int offset) { return spread_lanes(a[offset + k], a[offset + k + 1]); };
    auto along = [&](int offset) { return spread_lanes(d[offset + k], d[offset + k + 1]); };
    PairLanes& P = groups[g];
    const L dQ = along(0), dS = along(kPositions), deQ = along(kU), deS = along(kU + kPositions);
    P.Q = at(0) + T * dQ;
    P.S = at(kPositions) + T * dS;
    const L invQ = homotopy::reciprocal(P.Q), invS = homotopy::reciprocal(P.S);
    P.Qb = (one + (at(kU) + T * deQ)) * invQ;
    P.Sb = (one + (at(kU + kPositions) + T * deS)) * invS;
    if (fd) {
      P.dQ = dQ;
      P.dS = dS;
      P.dQb = (deQ - P.Qb * dQ) * invQ;
      P.dSb = (deS - P.Sb * dS) * invS;
    }
  }
  evaluate_stephenson_pairs(x, groups, f, jx, fd);
}

void TaskSpaceSystem::evaluate_directional(const ComplexDD* x, const ComplexDD* w, const ComplexDD* dw,
                                           ComplexDD* f, ComplexDD* jx, ComplexDD* fdp) const {
  PositionGroupsDD groups;
  task_space_lanes(w, fdp ? dw : nullptr, groups);
  evaluate_stephenson_lanes(x, groups, f, jx, fdp);
}

}  // namespace sixbar::mechanism

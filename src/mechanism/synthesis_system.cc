#include "mechanism/synthesis_system.h"

#include <algorithm>
#include <cmath>

#include "mechanism/stephenson_equations.h"

namespace sixbar::mechanism {

namespace {

template <class T>
void evaluate_system(const T* x, const T* p, T* f, T* jx, T* jp) {
  constexpr int n = 10;
  if (jp) std::fill(jp, jp + n * kNumParameters, T(0.0));
  T dx[n], dp[4];
  for (int j = 1; j <= kPositions; ++j) {
    const int i = j - 1;  // equation row
    f[i] = stephenson_equation(x, p[index_Q(j)], p[index_S(j)], p[index_Qb(j)], p[index_Sb(j)],
                               jx ? dx : nullptr, jp ? dp : nullptr);
    if (jx)
      for (int k = 0; k < n; ++k) jx[i + n * k] = dx[k];
    if (jp) {
      jp[i + n * index_Q(j)] = dp[0];
      jp[i + n * index_S(j)] = dp[1];
      jp[i + n * index_Qb(j)] = dp[2];
      jp[i + n * index_Sb(j)] = dp[3];
    }
  }
}

}  // namespace

void SynthesisSystem::evaluate(const Complex* x, const Complex* p, Complex* f, Complex* jx, Complex* jp) const {
  evaluate_system(x, p, f, jx, jp);
}

void SynthesisSystem::evaluate(const homotopy::ComplexDD* x, const homotopy::ComplexDD* p,
                               homotopy::ComplexDD* f, homotopy::ComplexDD* jx,
                               homotopy::ComplexDD* jp) const {
  evaluate_system(x, p, f, jx, jp);
}

double relative_residual(const Unknowns& x, const Parameters& p) {
  double worst = 0;
  for (int j = 1; j <= kPositions; ++j) {
    const auto e = equation_parts(x.data(), p[index_Q(j)], p[index_S(j)], p[index_Qb(j)], p[index_Sb(j)]);
    const double scale = std::abs(e.N * e.Nb) + std::norm(e.Delta);
    worst = std::max(worst, std::abs(e.E) / (scale > 0 ? scale : 1.0));
  }
  return worst;
}

}  // namespace sixbar::mechanism

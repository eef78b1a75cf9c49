#include "mechanism/newton.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sixbar::mechanism {

namespace {

using homotopy::Complex;
using homotopy::ComplexDD;

double magnitude(const Complex& z) { return std::abs(z); }
double magnitude(const ComplexDD& z) { return double(homotopy::abs(z)); }

// Solves J dx = -f in place by Gaussian elimination with partial pivoting (J column-major n x n, f
// overwritten by dx). Returns the ratio of the smallest to the largest pivot magnitude.
template <class T>
double solve_newton_step(int n, T* J, T* f) {
  double largest = 0, smallest = 1e300;
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    for (int r = k + 1; r < n; ++r)
      if (magnitude(J[r + n * k]) > magnitude(J[pivot + n * k])) pivot = r;
    if (pivot != k) {
      for (int c = 0; c < n; ++c) std::swap(J[k + n * c], J[pivot + n * c]);
      std::swap(f[k], f[pivot]);
    }
    const T d = J[k + n * k];
    largest = std::max(largest, magnitude(d));
    smallest = std::min(smallest, magnitude(d));
    if (magnitude(d) == 0) return 0;
    for (int r = k + 1; r < n; ++r) {
      const T m = J[r + n * k] / d;
      if (magnitude(m) == 0) continue;
      for (int c = k + 1; c < n; ++c) J[r + n * c] -= m * J[k + n * c];
      f[r] -= m * f[k];
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    T s = f[k];
    for (int c = k + 1; c < n; ++c) s -= J[k + n * c] * f[c];
    f[k] = s / J[k + n * k];
  }
  for (int k = 0; k < n; ++k) f[k] = -f[k];
  return largest > 0 ? smallest / largest : 0;
}

template <class T>
NewtonResult newton_loop(const homotopy::System& system, const T* p, T* x, const NewtonOptions& options) {
  const int n = system.num_variables();
  const auto size_n = static_cast<std::size_t>(n);
  std::vector<T> f(size_n), jx(size_n * size_n);  // once per call
  NewtonResult result;
  double previous = 0;
  for (int it = 1; it <= options.max_iterations; ++it) {
    system.evaluate(x, p, f.data(), jx.data(), nullptr);
    if (!(solve_newton_step(n, jx.data(), f.data()) > 1e-15)) {
      result.code = NewtonCode::singular_jacobian;
      return result;
    }
    double size = 0, step = 0;
    for (int k = 0; k < n; ++k) {
      x[k] += f[k];
      size = std::max(size, magnitude(x[k]));
      step = std::max(step, magnitude(f[k]));
    }
    result.iterations = it;
    result.last_step = step;
    // Converged at the tolerance, or at the precision floor of an ill-conditioned point: the correction
    // has stopped shrinking while already below sqrt(step_tolerance).
    const bool floor = it > 1 && step > 0.5 * previous && step <= std::sqrt(options.step_tolerance) * (1 + size);
    if (step <= options.step_tolerance * (1 + size) || floor) {
      result.code = NewtonCode::converged;
      return result;
    }
    previous = step;
  }
  return result;
}

}  // namespace

NewtonResult newton_refine(const homotopy::System& system, const Complex* p, Complex* x,
                           const NewtonOptions& options) {
  return newton_loop(system, p, x, options);
}

NewtonResult newton_refine(const homotopy::System& system, const ComplexDD* p, ComplexDD* x,
                           const NewtonOptions& options) {
  return newton_loop(system, p, x, options);
}

}  // namespace sixbar::mechanism

#include "homotopy/deflated_newton.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "homotopy/linear_solver.h"

namespace sixbar::homotopy {
namespace {

double scale_of(const std::vector<Complex>& x) {
  double s = 1;
  for (const Complex& v : x) s = std::max(s, std::abs(v));
  return s;
}

// max_k |a_k - b_k| / max(1, max_k |b_k|).
double relative_distance(const std::vector<ComplexDD>& a, const std::vector<Complex>& b) {
  double d = 0;
  for (std::size_t k = 0; k < b.size(); ++k) d = std::max(d, std::abs(to_double(a[k] - ComplexDD(b[k]))));
  return d / scale_of(b);
}

class DeflatedNewton {
 public:
  DeflatedNewton(const System& system, const std::vector<Complex>& p, const std::vector<std::vector<Complex>>& known)
      : system_(system), n_(system.num_variables()), p_(p.begin(), p.end()), known_(known),
        f_(static_cast<std::size_t>(n_)), j_(static_cast<std::size_t>(n_ * n_)), lu_(n_) {}

  // Iterates from x; true when it converged to a root of F (x then holds it). Each step is the deflated
  // Newton step, halved until the deflated residual ||m F|| decreases (near a near-double pair plain Newton
  // wanders about the pair's midpoint, where J is nearly singular).
  bool run(std::vector<ComplexDD>& x, const DeflationOptions& options) {
    const double scale = scale_of(known_.front());
    double previous = std::numeric_limits<double>::infinity();
    double merit = deflated_residual(x, options);
    std::vector<ComplexDD> s(static_cast<std::size_t>(n_)), trial(static_cast<std::size_t>(n_));
    for (int it = 0; it < options.max_iterations; ++it) {
      system_.evaluate(x.data(), p_.data(), f_.data(), j_.data(), nullptr);
      if (!lu_.factor(j_.data())) return false;
      for (int k = 0; k < n_; ++k) s[static_cast<std::size_t>(k)] = -f_[static_cast<std::size_t>(k)];
      lu_.solve(s.data());
      double step = 0;
      for (const ComplexDD& v : s) step = std::max(step, std::abs(to_double(v)));
      if (!std::isfinite(step)) return false;
      if (step <= options.converged * scale) return true;
      // At a badly conditioned root the updates stop shrinking at the noise floor of double-double.
      if (step <= options.noise_floor * scale && step > 0.5 * previous) return true;
      previous = step;
      double tau = step_scale(x, s, options);
      for (int halving = 0; halving < 30; ++halving, tau *= 0.5) {
        for (int k = 0; k < n_; ++k)
          trial[static_cast<std::size_t>(k)] = x[static_cast<std::size_t>(k)] + ComplexDD(tau) * s[static_cast<std::size_t>(k)];
        const double m = deflated_residual(trial, options);
        if (m < merit || step <= options.noise_floor * scale) {
          merit = m;
          break;
        }
      }
      x.swap(trial);
    }
    return false;
  }

 private:
  // m(x) = prod_r (||x - r||^-power + shift).
  double deflation(const std::vector<ComplexDD>& x, const DeflationOptions& o) const {
    double m = 1;
    for (const auto& r : known_) {
      double d2 = 0;
      for (int k = 0; k < n_; ++k)
        d2 += std::norm(to_double(x[static_cast<std::size_t>(k)] - ComplexDD(r[static_cast<std::size_t>(k)])));
      m *= std::pow(d2, -0.5 * o.power) + o.shift;
    }
    return m;
  }
  // ||m(x) F(x)||_inf, evaluated in double-double.
  double deflated_residual(const std::vector<ComplexDD>& x, const DeflationOptions& o) {
    system_.evaluate(x.data(), p_.data(), f_.data(), nullptr, nullptr);
    double f = 0;
    for (const ComplexDD& v : f_) f = std::max(f, std::abs(to_double(v)));
    return std::isfinite(f) ? f * deflation(x, o) : std::numeric_limits<double>::infinity();
  }

  // 1 / (1 - Dm(s) / m) for m = prod_r (||x - r||^-power + shift), in double (it only scales the step).
  double step_scale(const std::vector<ComplexDD>& x, const std::vector<ComplexDD>& s, const DeflationOptions& o) const {
    double ratio = 0;  // Dm(s) / m = sum_r Dm_r(s) / m_r
    for (const auto& r : known_) {
      double d2 = 0, dot = 0;  // ||x - r||^2 and Re((x - r)^H s)
      for (int k = 0; k < n_; ++k) {
        const Complex e = to_double(x[static_cast<std::size_t>(k)] - ComplexDD(r[static_cast<std::size_t>(k)]));
        d2 += std::norm(e);
        dot += std::real(std::conj(e) * to_double(s[static_cast<std::size_t>(k)]));
      }
      if (d2 <= 0) return 1;
      const double dp = std::pow(d2, -0.5 * o.power);  // ||x - r||^-power
      ratio += -o.power * dp * dot / d2 / (dp + o.shift);
    }
    const double tau = 1 / (1 - ratio);
    return std::isfinite(tau) ? tau : 1;
  }

  const System& system_;
  int n_;
  std::vector<ComplexDD> p_;
  const std::vector<std::vector<Complex>>& known_;
  std::vector<ComplexDD> f_, j_;
  DenseLU<ComplexDD> lu_;
};

}  // namespace

std::optional<std::vector<Complex>> deflated_root_near(const System& system, const std::vector<Complex>& p,
                                                       const std::vector<std::vector<Complex>>& known,
                                                       const DeflationOptions& options) {
  if (known.empty()) return std::nullopt;
  const std::vector<Complex>& centre = known.front();
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> g;
  DeflatedNewton newton(system, p, known);
  for (const double radius : options.radii) {
    for (int start = 0; start < options.starts_per_radius; ++start) {
      std::vector<ComplexDD> x(centre.size());
      for (std::size_t k = 0; k < centre.size(); ++k) {
        const Complex direction = Complex(g(rng), g(rng)) / std::sqrt(2.0);
        x[k] = ComplexDD(centre[k] + radius * std::max(1.0, std::abs(centre[k])) * direction);
      }
      if (!newton.run(x, options)) continue;
      const bool is_new = std::all_of(known.begin(), known.end(), [&](const std::vector<Complex>& r) {
        return relative_distance(x, r) > options.distinct;
      });
      if (!is_new) continue;
      std::vector<Complex> root(x.size());
      for (std::size_t k = 0; k < x.size(); ++k) root[k] = to_double(x[k]);
      return root;
    }
  }
  return std::nullopt;
}

}  // namespace sixbar::homotopy

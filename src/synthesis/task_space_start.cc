#include "synthesis/task_space_start.h"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "mechanism/linkage.h"
#include "mechanism/synthesis_system.h"
#include "mechanism/task_space_system.h"

namespace sixbar::synthesis {
namespace {

using homotopy::Complex;

// Samples of the Laurent polynomial on the unit circle; its exponents lie in (-kSamples/2, kSamples/2), so
// the discrete Fourier transform gives its coefficients exactly (E_j has degree 3 in S_j and in Sb_j).
constexpr int kSamples = 32;

// E_j at S_j = s, Sb_j = 1/s (the other parameters as in p), and its derivative along that curve.
Complex equation_on_task_space(const mechanism::SynthesisSystem& system, const std::vector<Complex>& x,
                               std::vector<Complex>& p, int j, Complex s, Complex* derivative) {
  const auto is = static_cast<std::size_t>(mechanism::index_S(j)), isb = static_cast<std::size_t>(mechanism::index_Sb(j));
  const auto row = static_cast<std::size_t>(j - 1);
  p[is] = s;
  p[isb] = 1.0 / s;
  thread_local std::vector<Complex> f(mechanism::kNumUnknowns), jp(mechanism::kNumUnknowns * mechanism::kNumParameters);
  system.evaluate(x.data(), p.data(), f.data(), nullptr, derivative ? jp.data() : nullptr);
  if (derivative) *derivative = jp[row + mechanism::kNumUnknowns * is] - jp[row + mechanism::kNumUnknowns * isb] / (s * s);
  return f[row];
}

// The roots of E_j(s, 1/s) s^lowest, a polynomial: its coefficients from the samples, the roots of its
// companion matrix.
Eigen::VectorXcd laurent_roots(const mechanism::SynthesisSystem& system, const std::vector<Complex>& x,
                               std::vector<Complex>& p, int j) {
  std::vector<Complex> samples(kSamples);
  for (int n = 0; n < kSamples; ++n)
    samples[static_cast<std::size_t>(n)] =
        equation_on_task_space(system, x, p, j, std::polar(1.0, 2 * std::numbers::pi * n / kSamples), nullptr);
  std::vector<Complex> c(kSamples);  // c[k + kSamples/2]: the coefficient of s^k
  double largest = 0;
  for (int k = -kSamples / 2; k < kSamples / 2; ++k) {
    Complex sum = 0;
    for (int n = 0; n < kSamples; ++n)
      sum += samples[static_cast<std::size_t>(n)] * std::polar(1.0, -2 * std::numbers::pi * k * n / kSamples);
    c[static_cast<std::size_t>(k + kSamples / 2)] = sum / static_cast<double>(kSamples);
    largest = std::max(largest, std::abs(sum) / kSamples);
  }
  int low = 0, high = kSamples - 1;
  while (low < high && std::abs(c[static_cast<std::size_t>(low)]) <= 1e-12 * largest) ++low;
  while (high > low && std::abs(c[static_cast<std::size_t>(high)]) <= 1e-12 * largest) --high;
  const int degree = high - low;
  Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
  for (int r = 1; r < degree; ++r) companion(r, r - 1) = 1.0;
  for (int r = 0; r < degree; ++r)
    companion(r, degree - 1) = -c[static_cast<std::size_t>(low + r)] / c[static_cast<std::size_t>(high)];
  return Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(companion, false).eigenvalues();
}

}  // namespace

StartPair random_task_space_start_pair(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  const mechanism::SynthesisSystem system;
  StartPair pair;
  pair.x.resize(mechanism::kNumUnknowns);
  for (auto& v : pair.x) v = {g(rng), g(rng)};
  std::vector<Complex> p(mechanism::kNumParameters);
  for (int j = 1; j <= mechanism::kPositions; ++j) {
    const Complex q = std::polar(std::exp(0.2 * g(rng)), angle(rng));  // as random_task_space_point draws u
    p[static_cast<std::size_t>(mechanism::index_Q(j))] = q;
    p[static_cast<std::size_t>(mechanism::index_Qb(j))] = 1.0 / q;
  }
  for (int j = 1; j <= mechanism::kPositions; ++j) {
    const Eigen::VectorXcd roots = laurent_roots(system, pair.x, p, j);
    std::uniform_int_distribution<Eigen::Index> pick(0, roots.size() - 1);
    Complex s = roots(pick(rng));
    // Newton on E_j(s, 1/s) itself removes the companion matrix's round-off.
    for (int it = 0; it < 8; ++it) {
      Complex slope;
      const Complex e = equation_on_task_space(system, pair.x, p, j, s, &slope);
      s -= e / slope;
    }
    equation_on_task_space(system, pair.x, p, j, s, nullptr);  // leaves p at the polished root
  }
  pair.parameters = mechanism::task_space_coordinates(p);
  for (int k = mechanism::kTaskSpaceDimension; k < mechanism::kNumParameters; ++k)
    pair.parameters[static_cast<std::size_t>(k)] = 0.0;  // on the task space exactly: Qb = 1/Q, Sb = 1/S
  return pair;
}

}  // namespace sixbar::synthesis

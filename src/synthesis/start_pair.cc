#include "synthesis/start_pair.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "mechanism/synthesis_system.h"

namespace sixbar::synthesis {

using homotopy::Complex;

std::vector<Complex> random_stephenson_parameters(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<Complex> p(mechanism::kNumParameters);
  for (auto& v : p) v = std::polar(std::exp(0.2 * g(rng)), angle(rng));
  return p;
}

StartPair random_start_pair(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  mechanism::SynthesisSystem system;
  StartPair pair;
  pair.x.resize(mechanism::kNumUnknowns);
  for (auto& v : pair.x) v = {g(rng), g(rng)};
  pair.parameters = random_stephenson_parameters(rng);
  std::vector<Complex> f(mechanism::kNumUnknowns);
  std::uniform_int_distribution<int> pick(0, 2);
  std::vector<Complex> jp(mechanism::kNumUnknowns * mechanism::kNumParameters);
  for (int j = 1; j <= mechanism::kPositions; ++j) {
    const auto k = static_cast<std::size_t>(mechanism::index_Sb(j));
    const auto row = static_cast<std::size_t>(j - 1);
    // E_j(Sb) = c0 + c1 Sb + c2 Sb^2 + c3 Sb^3, interpolated from Sb = 0, 1, -1, 2.
    Complex e[4];
    const double at[4] = {0.0, 1.0, -1.0, 2.0};
    for (int s = 0; s < 4; ++s) {
      pair.parameters[k] = at[s];
      system.evaluate(pair.x.data(), pair.parameters.data(), f.data(), nullptr, nullptr);
      e[s] = f[row];
    }
    Complex c0 = e[0], c2 = 0.5 * (e[1] + e[2]) - c0, odd = 0.5 * (e[1] - e[2]);
    Complex c3 = (0.5 * (e[3] - c0 - 4.0 * c2) - odd) / 3.0, c1 = odd - c3;
    Eigen::Matrix3cd companion = Eigen::Matrix3cd::Zero();
    companion(1, 0) = companion(2, 1) = 1.0;
    companion(0, 2) = -c0 / c3;
    companion(1, 2) = -c1 / c3;
    companion(2, 2) = -c2 / c3;
    Eigen::ComplexEigenSolver<Eigen::Matrix3cd> roots(companion, false);
    Complex sb = roots.eigenvalues()(pick(rng));
    // Newton on E_j(Sb) itself removes the interpolation's round-off.
    for (int it = 0; it < 8; ++it) {
      pair.parameters[k] = sb;
      system.evaluate(pair.x.data(), pair.parameters.data(), f.data(), nullptr, jp.data());
      sb -= f[row] / jp[row + mechanism::kNumUnknowns * k];
    }
    pair.parameters[k] = sb;
  }
  return pair;
}

}  // namespace sixbar::synthesis

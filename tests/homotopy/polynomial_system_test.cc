#include "homotopy/polynomial_system.h"

#include <filesystem>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "homotopy/expanded_polynomial.h"

namespace sixbar::homotopy {
namespace {

const std::filesystem::path kSystems = std::filesystem::path(SIXBAR_SOURCE_DIR) / "examples" / "systems";

std::vector<Complex> random_point(std::mt19937_64& rng, int n) {
  std::normal_distribution<double> g;
  std::vector<Complex> x(n);
  for (auto& v : x) v = {g(rng), g(rng)};
  return x;
}

std::vector<Complex> values(const System& s, const std::vector<Complex>& x, const std::vector<Complex>& p) {
  std::vector<Complex> f(s.num_variables());
  s.evaluate(x.data(), p.data(), f.data(), nullptr, nullptr);
  return f;
}

// Katsura-N written out directly: x0 + 2 sum x_i = 1 and sum_{i=-N..N} x_|i| x_|m-i| = x_m.
std::vector<Complex> katsura_by_hand(const std::vector<Complex>& x) {
  const int n = static_cast<int>(x.size()) - 1;
  auto u = [&](int i) { return std::abs(i) <= n ? x[std::abs(i)] : Complex(0); };
  std::vector<Complex> f;
  Complex s = x[0] - 1.0;
  for (int i = 1; i <= n; ++i) s += 2.0 * x[i];
  f.push_back(s);
  for (int m = 0; m < n; ++m) {
    Complex t = -x[m];
    for (int i = -n; i <= n; ++i) t += u(i) * u(m - i);
    f.push_back(t);
  }
  return f;
}

TEST(PolynomialSystem, KatsuraMatchesItsDefinitionAtRandomPoints) {
  PolynomialSystem s = PolynomialSystem::from_file(kSystems / "katsura-6.input");
  ASSERT_EQ(s.num_variables(), 7);
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    auto x = random_point(rng, 7);
    auto f = values(s, x, {});
    auto expected = katsura_by_hand(x);
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(std::abs(f[i] - expected[i]), 0, 1e-13);
  }
}

TEST(PolynomialSystem, CyclicMatchesItsDefinitionAtRandomPoints) {
  PolynomialSystem s = PolynomialSystem::from_file(kSystems / "cyclic-5.input");
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    auto x = random_point(rng, 5);
    auto f = values(s, x, {});
    for (int k = 1; k < 5; ++k) {
      Complex sum = 0;
      for (int i = 0; i < 5; ++i) {
        Complex prod = 1;
        for (int j = 0; j < k; ++j) prod *= x[(i + j) % 5];
        sum += prod;
      }
      EXPECT_NEAR(std::abs(f[k - 1] - sum), 0, 1e-12);
    }
    Complex prod = 1;
    for (auto v : x) prod *= v;
    EXPECT_NEAR(std::abs(f[4] - (prod - 1.0)), 0, 1e-12);
  }
}

// A rational system with parameters and constants exercises every operator and both Jacobians.
const char* kMixed =
    "INPUT\n variable_group x, y;\n variable_group z;\n parameter p, q;\n constant c;\n c = 0.5 - 1.25*I;\n"
    " function f1, f2, f3;\n s = x*y - p;\n"
    " f1 = s^3 - c*z/(1 + y^2) + q*x;\n f2 = (x - y)^2*(z + p*q) - 3;\n f3 = -z^4/q + x*y*z - s/(x + 2);\nEND;";

TEST(PolynomialSystem, JacobiansMatchCentralDifferences) {
  for (const std::string& source : {std::string("mixed"), std::string("katsura-5"), std::string("cyclic-6")}) {
    PolynomialSystem s = source == "mixed" ? PolynomialSystem(parse_bertini(kMixed, "mixed"))
                                           : PolynomialSystem::from_file(kSystems / (source + ".input"));
    const int n = s.num_variables(), m = s.num_parameters();
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
      auto x = random_point(rng, n);
      auto p = random_point(rng, m);
      std::vector<Complex> f(n), jx(n * n), jp(n * m), f_only(n);
      s.evaluate(x.data(), p.data(), f.data(), jx.data(), m ? jp.data() : nullptr);
      s.evaluate(x.data(), p.data(), f_only.data(), nullptr, nullptr);
      for (int i = 0; i < n; ++i) EXPECT_EQ(f[i], f_only[i]);  // every program variant computes the same f
      const double h = 1e-6;
      auto check = [&](std::vector<Complex>& v, int k, const Complex* column, const char* what) {
        // Complex-differentiable: a real step gives the derivative. O(h^2) central difference.
        Complex saved = v[k];
        v[k] = saved + h;
        auto fp = values(s, x, p);
        v[k] = saved - h;
        auto fm = values(s, x, p);
        v[k] = saved;
        for (int i = 0; i < n; ++i) {
          Complex fd = (fp[i] - fm[i]) / (2 * h);
          EXPECT_NEAR(std::abs(column[i] - fd), 0, 1e-6 * (1 + std::abs(fd))) << source << " " << what << k;
        }
      };
      for (int k = 0; k < n; ++k) check(x, k, jx.data() + n * k, "x");
      for (int l = 0; l < m; ++l) check(p, l, jp.data() + n * l, "p");
    }
  }
}

TEST(PolynomialSystem, DoubleDoubleAgreesWithDoubleAndResolvesFurther) {
  PolynomialSystem s(parse_bertini(kMixed, "mixed"));
  std::mt19937_64 rng(4);
  auto x = random_point(rng, 3);
  auto p = random_point(rng, 2);
  std::vector<ComplexDD> xd(x.begin(), x.end()), pd(p.begin(), p.end()), fd(3), jxd(9), jpd(6);
  std::vector<Complex> f(3), jx(9), jp(6);
  s.evaluate(x.data(), p.data(), f.data(), jx.data(), jp.data());
  s.evaluate(xd.data(), pd.data(), fd.data(), jxd.data(), jpd.data());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(static_cast<Complex>(fd[i]) - f[i]), 0, 1e-12 * std::abs(f[i]));
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(std::abs(static_cast<Complex>(jxd[i]) - jx[i]), 0, 1e-12 * (1 + std::abs(jx[i])));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(std::abs(static_cast<Complex>(jpd[i]) - jp[i]), 0, 1e-12 * (1 + std::abs(jp[i])));

  // 3x - 1 at x = 1/3 in double-double: zero to about 1e-32, far below double's 1e-17.
  PolynomialSystem third(parse_bertini("INPUT variable_group x; function f; f = 3*x - 1; END;", "third"));
  ComplexDD x3 = ComplexDD(DD(1.0) / DD(3.0)), f3;
  third.evaluate(&x3, nullptr, &f3, nullptr, nullptr);
  EXPECT_LT(std::abs(f3.re.hi), 1e-31);
}

TEST(PolynomialSystem, DegreesAreExactTotalDegrees) {
  EXPECT_EQ(PolynomialSystem::from_file(kSystems / "katsura-4.input").degrees(), (std::vector<int>{1, 2, 2, 2, 2}));
  EXPECT_EQ(PolynomialSystem::from_file(kSystems / "cyclic-5.input").degrees(), (std::vector<int>{1, 2, 3, 4, 5}));
  // Cancellation lowers the degree below the structural bound; a parameter coefficient does not.
  PolynomialSystem s(parse_bertini(
      "INPUT variable_group x, y; parameter p; function f, g; f = (x+y+1)^2 - (x+y)^2 - y; g = p*x^3*y/2 - 1; END;",
      "cancel"));
  EXPECT_EQ(s.degrees(), (std::vector<int>{1, 4}));
  PolynomialSystem rational(parse_bertini("INPUT variable_group x; function f; f = 1/x - 2; END;", "rational"));
  EXPECT_FALSE(rational.is_polynomial());
  EXPECT_TRUE(rational.degrees().empty());
}

TEST(PolynomialSystem, ExpansionReproducesTheValues) {
  PolynomialSystem s = PolynomialSystem::from_file(kSystems / "cyclic-5.input");
  auto expanded = expand(s.parsed().graph, s.parsed().function_roots, 5, {});
  ASSERT_TRUE(expanded.has_value());
  EXPECT_EQ((*expanded)[2].size(), 5u);  // x1x2x3 + x2x3x4 + ... : five monomials
  std::mt19937_64 rng(5);
  auto x = random_point(rng, 5);
  auto f = values(s, x, {});
  for (int i = 0; i < 5; ++i) {
    Complex v = 0;
    for (const auto& [mono, c] : (*expanded)[i]) {
      Complex t = static_cast<Complex>(c);
      for (int k = 0; k < 5; ++k) t *= std::pow(x[k], mono[k]);
      v += t;
    }
    EXPECT_NEAR(std::abs(v - f[i]), 0, 1e-12);
  }
}

TEST(PolynomialSystem, ConcurrentEvaluationGivesIdenticalResults) {
  PolynomialSystem s = PolynomialSystem::from_file(kSystems / "katsura-8.input");
  const int n = s.num_variables();
  std::mt19937_64 rng(6);
  std::vector<std::vector<Complex>> points;
  for (int i = 0; i < 64; ++i) points.push_back(random_point(rng, n));
  auto run = [&](std::vector<std::vector<Complex>>& out) {
    for (int rep = 0; rep < 20; ++rep)
      for (std::size_t i = 0; i < points.size(); ++i) {
        out[i].assign(n + n * n, 0.0);
        s.evaluate(points[i].data(), nullptr, out[i].data(), out[i].data() + n, nullptr);
      }
  };
  std::vector<std::vector<Complex>> a(points.size()), b(points.size()), serial(points.size());
  run(serial);
  std::thread t1([&] { run(a); }), t2([&] { run(b); });
  t1.join();
  t2.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

}  // namespace
}  // namespace sixbar::homotopy

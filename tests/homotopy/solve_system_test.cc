// End to end through the user-system path: Bertini input files -> PolynomialSystem -> total-degree
// solve, on systems with known root counts; every solution verified by its residual, and the solution
// sets cross-checked against PHCpack's blackbox solver on the same systems.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <map>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "homotopy/expanded_polynomial.h"
#include "homotopy/polynomial_system.h"
#include "homotopy/solve.h"

namespace sixbar::homotopy {
namespace {

namespace fs = std::filesystem;
const fs::path kSystems = fs::path(SIXBAR_SOURCE_DIR) / "examples" / "systems";

struct Solved {
  SolveSummary summary;
  std::vector<std::vector<Complex>> nonsingular;  // distinct successes
};

Solved solve_file(const std::string& name, int threads = 2) {
  PolynomialSystem system = PolynomialSystem::from_file(kSystems / (name + ".input"));
  Solved out;
  SolveOptions options;
  options.threads = threads;
  out.summary = solve_total_degree(system, {}, options, [&](const Endpoint& e) {
    if (e.result.code == PathCode::success && !e.duplicate) out.nonsingular.push_back(e.result.x);
  });
  return out;
}

// max_i |F_i(x)| evaluated here, independently of the tracker's refinement.
double residual(const System& s, const std::vector<Complex>& x) {
  std::vector<Complex> f(s.num_variables());
  s.evaluate(x.data(), nullptr, f.data(), nullptr, nullptr);
  double r = 0;
  for (Complex v : f) r = std::max(r, std::abs(v));
  return r;
}

struct KnownCount {
  const char* name;
  std::size_t paths, solutions;
};

void PrintTo(const KnownCount& k, std::ostream* os) { *os << k.name; }

class SolveSystemKnownCounts : public ::testing::TestWithParam<KnownCount> {};

TEST_P(SolveSystemKnownCounts, FindsEverySolutionWithSmallResidual) {
  const KnownCount& k = GetParam();
  PolynomialSystem system = PolynomialSystem::from_file(kSystems / (std::string(k.name) + ".input"));
  Solved solved = solve_file(k.name);
  EXPECT_EQ(solved.summary.paths, k.paths);
  EXPECT_EQ(solved.summary.nonsingular_finite, k.solutions);
  EXPECT_EQ(solved.summary.failed, 0u);
  ASSERT_EQ(solved.nonsingular.size(), k.solutions);
  for (const auto& x : solved.nonsingular) {
    double scale = 1;
    for (Complex v : x) scale = std::max(scale, std::abs(v));
    EXPECT_LT(residual(system, x), 1e-10 * scale * scale);
  }
}

// katsura-n: 2^n solutions, all finite, Bezout number 2^n. cyclic-n: 70 and 156 of 5! and 6! paths.
INSTANTIATE_TEST_SUITE_P(Systems, SolveSystemKnownCounts,
                         ::testing::Values(KnownCount{"katsura-2", 4, 4}, KnownCount{"katsura-3", 8, 8},
                                           KnownCount{"katsura-4", 16, 16}, KnownCount{"katsura-5", 32, 32},
                                           KnownCount{"katsura-6", 64, 64}, KnownCount{"katsura-7", 128, 128},
                                           KnownCount{"katsura-8", 256, 256}, KnownCount{"cyclic-5", 120, 70},
                                           KnownCount{"cyclic-6", 720, 156}),
                         [](const auto& case_info) {
                           std::string n = case_info.param.name;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(SolveSystem, SameSolutionsWhateverTheThreadCount) {
  Solved one = solve_file("katsura-5", 1), two = solve_file("katsura-5", 2);
  EXPECT_EQ(one.nonsingular, two.nonsingular);
}

// ---- PHCpack cross-check ----------------------------------------------------------------------------

bool have_phc() { return std::system("command -v phc >/dev/null 2>&1") == 0; }

// PHCpack's input: the number of equations, then the expanded polynomials; variables renamed v1..vn
// (PHCpack reserves e, E, i and I).
std::string phc_input(const PolynomialSystem& system) {
  const int n = system.num_variables();
  auto expanded = expand(system.parsed().graph, system.parsed().function_roots, n, {});
  if (!expanded) return "";
  std::vector<std::string> names;
  for (int k = 0; k < n; ++k) {
    std::string name = "v";
    name += std::to_string(k + 1);
    names.push_back(name);
  }
  std::string text = std::to_string(n) + "\n";
  for (const auto& p : *expanded) text += to_phc_text(p, names) + "\n";
  return text;
}

// The solution list phc -b appends to its input file: "THE SOLUTIONS :", "count n", then blocks whose
// lines " vK : re im" give the coordinates and "== err : . = rco : R = res : . ==" the conditioning.
// Returns the regular ones (inverse condition above 1e-8).
std::vector<std::vector<Complex>> read_phc_solutions(const fs::path& path, int n) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.find("THE SOLUTIONS") == std::string::npos) {
  }
  std::vector<std::vector<Complex>> out;
  std::vector<Complex> x(n);
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first, colon;
    words >> first;
    if (first.size() > 1 && first[0] == 'v') {
      double re, im;
      words >> colon >> re >> im;
      x[std::stoi(first.substr(1)) - 1] = {re, im};
    } else if (first == "==") {
      std::size_t at = line.find("rco :");
      if (at != std::string::npos && std::stod(line.substr(at + 5)) > 1e-8) out.push_back(x);
    }
  }
  return out;
}

double distance(const std::vector<Complex>& a, const std::vector<Complex>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  return d;
}

class PhcpackCrossCheck : public ::testing::TestWithParam<const char*> {};

TEST_P(PhcpackCrossCheck, SameSolutionSetAsPhcBlackbox) {
  if (!have_phc()) GTEST_SKIP() << "phc (Debian package phcpack) is not on PATH: PHCpack cross-check skipped";
  const std::string name = GetParam();
  PolynomialSystem system = PolynomialSystem::from_file(kSystems / (name + ".input"));
  const fs::path dir = fs::temp_directory_path() / ("sixbar_phc_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "system.phc") << phc_input(system);
  const std::string command = "cd '" + dir.string() + "' && phc -0 -b system.phc system.out >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  auto theirs = read_phc_solutions(dir / "system.phc", system.num_variables());
  Solved ours = solve_file(name);

  EXPECT_EQ(theirs.size(), ours.nonsingular.size());
  std::vector<char> used(ours.nonsingular.size(), 0);
  for (const auto& y : theirs) {
    std::size_t best = 0;
    double best_d = 1e300;
    for (std::size_t k = 0; k < ours.nonsingular.size(); ++k) {
      double d = distance(ours.nonsingular[k], y);
      if (d < best_d) best_d = d, best = k;
    }
    EXPECT_LT(best_d, 1e-6) << "a PHCpack solution of " << name << " that we did not find";
    if (best_d < 1e-6) {
      EXPECT_FALSE(used[best]) << "two PHCpack solutions matched the same one of ours";
      used[best] = 1;
    }
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Systems, PhcpackCrossCheck, ::testing::Values("katsura-4", "katsura-5", "cyclic-5"),
                         [](const auto& case_info) {
                           std::string n = case_info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });


// Badly scaled systems of PHCpack's demo collection (issue 27): every reported root is checked by its
// residual relative to the size of its terms, and the counts against the 60-digit Newton count.
std::vector<std::vector<Complex>> solve_badly_scaled(const std::string& name, bool deep, SolveSummary& summary) {
  PolynomialSystem system = PolynomialSystem::from_file(kSystems / (name + ".input"));
  SolveOptions options;
  options.threads = 2;
  options.deep_endgame = deep;
  std::vector<std::vector<Complex>> found;
  summary = solve_total_degree(system, {}, options, [&](const Endpoint& e) {
    if (e.result.code == PathCode::success && !e.duplicate) found.push_back(e.result.x);
  });
  // |F_i(x)| against the sum of its terms' magnitudes |c| |x|^m (the size of the cancellation).
  std::vector<Complex> f(system.num_variables());
  for (const auto& x : found) {
    system.evaluate(x.data(), nullptr, f.data(), nullptr, nullptr);
    for (int i = 0; i < system.num_variables(); ++i) {
      double size = 0;
      for (const auto& [m, magnitude] : system.term_magnitudes()[i]) {
        double term = std::pow(10.0, magnitude);
        for (std::size_t j = 0; j < m.size(); ++j) term *= std::pow(std::abs(x[j]), m[j]);
        size += term;
      }
      EXPECT_LT(std::abs(f[i]), 1e-10 * size) << name << " equation " << i;
    }
  }
  return found;
}

TEST(SolveSystemBadlyScaled, CassouAllSixteenWithTheDeepEndgame) {
  SolveSummary summary;
  const auto found = solve_badly_scaled("cassou", true, summary);
  EXPECT_EQ(summary.paths, 1344u);
  EXPECT_EQ(found.size(), 16u);
  double largest = 0;  // the six roots with |x| ~ 1e4 are among them
  for (const auto& x : found)
    for (Complex v : x) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 5e3);
}

// pb601 has 18 nonsingular roots (60-digit Newton from every endpoint of ours and of PHCpack's, which
// calls three of them singular); unscaled, every path failed at t = 1.
TEST(SolveSystemBadlyScaled, Pb601FifteenAfterScalingAllEighteenWithTheDeepEndgame) {
  SolveSummary summary;
  const auto found = solve_badly_scaled("pb601", false, summary);
  EXPECT_EQ(summary.paths, 60u);
  EXPECT_EQ(summary.failed, 0u);
  EXPECT_GE(found.size(), 15u);
  const auto deep = solve_badly_scaled("pb601", true, summary);
  EXPECT_EQ(deep.size(), 18u);
  EXPECT_EQ(summary.at_infinity + summary.singular, 42u);
}

}  // namespace
}  // namespace sixbar::homotopy

// `sixbar solve-system` run as a user would: the built binary on example systems, a parameter homotopy
// checked against a direct solve, and bad input files that must be refused with a clear message.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"

#include "io/solutions_file.h"

namespace {

namespace fs = std::filesystem;
using CliRun = sixbar::test::CommandRun;
using sixbar::test::run_sixbar;
using Json = nlohmann::json;
using Complex = std::complex<double>;

fs::path scratch(const std::string& name) { return sixbar::test::scratch_dir("sixbar_solve_system_cli_test", name); }

fs::path write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string quoted(const fs::path& p) {
  std::string q = "'";
  q += p.string();
  q += "'";
  return q;
}

const fs::path kSystems = fs::path(SIXBAR_SOURCE_DIR) / "examples" / "systems";

TEST(SolveSystemCli, TotalDegreeWritesSummaryCsvAndBertiniFiles) {
  const fs::path out = scratch("katsura3");
  CliRun run = run_sixbar("solve-system " + quoted(kSystems / "katsura-3.input") + " --out " + quoted(out) + " --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "nonsingular finite 8")) << run.output;

  std::ifstream summary_file(out / "summary.json");
  Json summary = Json::parse(summary_file);
  EXPECT_EQ(summary["paths"], 8);  // Bezout number 1 * 2^3; katsura-3 has 2^3 solutions
  EXPECT_EQ(summary["nonsingular_finite"], 8);
  EXPECT_EQ(summary["singular"], 0);
  EXPECT_EQ(summary["at_infinity"], 0);
  EXPECT_EQ(summary["failed"], 0);
  EXPECT_GE(summary["seconds"].get<double>(), 0.0);

  // Every written solution satisfies katsura-3, evaluated here by hand.
  auto solutions = sixbar::io::read_solutions_text(out / "nonsingular_solutions", 4);
  ASSERT_EQ(solutions.size(), 8u);
  for (const auto& x : solutions) {
    Complex f[4] = {x[0] + 2.0 * (x[1] + x[2] + x[3]) - 1.0,
                    x[0] * x[0] + 2.0 * (x[1] * x[1] + x[2] * x[2] + x[3] * x[3]) - x[0],
                    2.0 * (x[0] * x[1] + x[1] * x[2] + x[2] * x[3]) - x[1],
                    2.0 * (x[0] * x[2] + x[1] * x[3]) + x[1] * x[1] - x[2]};
    for (Complex v : f) EXPECT_LT(std::abs(v), 1e-12);
  }
  // Real solutions: a subset, as many as summary.json says, with vanishing imaginary parts.
  auto real = sixbar::io::read_solutions_text(out / "real_solutions", 4);
  EXPECT_EQ(real.size(), summary["real"].get<std::size_t>());
  for (const auto& x : real)
    for (Complex v : x) EXPECT_LT(std::abs(v.imag()), 1e-8);

  std::ifstream csv(out / "solutions.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("path,class,residual,condition,x0_re,x0_im", 0), 0u) << header;
  int rows = 0;
  while (std::getline(csv, line)) rows += contains(line, ",nonsingular,") ? 1 : 0;
  EXPECT_EQ(rows, 8);
}

// pb601 (PHCpack's demo collection, coefficients from 1 to 6.25e13) has 18 nonsingular roots
// (tests/homotopy/solve_system_test.cc checks them in 60 digits); three lie where the homotopy reaches them
// only below |t| = 1e-15, which --deep-endgame follows paths at infinity down to. summary.json says which.
TEST(SolveSystemCli, DeepEndgameFlagFindsEveryRootOfABadlyScaledSystem) {
  for (const bool deep : {false, true}) {
    const fs::path out = scratch(deep ? "pb601_deep" : "pb601");
    CliRun run = run_sixbar("solve-system " + quoted(kSystems / "pb601.input") + " --out " + quoted(out) +
                            " --threads 2 --quiet" + (deep ? " --deep-endgame" : ""));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::ifstream summary_file(out / "summary.json");
    const Json summary = Json::parse(summary_file);
    EXPECT_EQ(summary["deep_endgame"], deep);
    EXPECT_EQ(summary["paths"], 60);
    EXPECT_EQ(summary["nonsingular_finite"], deep ? 18 : 15);
    EXPECT_EQ(summary["nonsingular_finite"].get<int>() + summary["singular"].get<int>() +
                  summary["at_infinity"].get<int>() + summary["failed"].get<int>(),
              60);
  }
}

// x^2 + y^2 = a, x y = b: four solutions for generic (a, b), so a parameter homotopy from one (a, b)
// must reach the four solutions a direct total-degree solve finds at another.
const char* kCircleHyperbola =
    "% circle and hyperbola\nINPUT\n  variable_group x, y;\n  parameter a, b;\n  a = 2;\n  b = 0.5 + 0.25*I;\n"
    "  function f, g;\n  f = x^2 + y^2 - a;\n  g = x*y - b;\nEND;\n";

TEST(SolveSystemCli, ParameterHomotopyReachesTheDirectSolve) {
  const fs::path dir = scratch("parameter");
  const fs::path system = write_file(dir / "circle.input", kCircleHyperbola);
  CliRun start = run_sixbar("solve-system " + quoted(system) + " --out " + quoted(dir / "start"));
  ASSERT_EQ(start.exit_code, 0) << start.output;
  const fs::path start_parameters = write_file(dir / "start_parameters", "2\n\n2 0\n0.5 0.25\n");
  const fs::path target_parameters = write_file(dir / "target_parameters", "-1.5 0.75\n0.3 -2\n");

  CliRun moved = run_sixbar("solve-system " + quoted(system) + " --out " + quoted(dir / "moved") + " --start-parameters " +
                         quoted(start_parameters) + " --start-solutions " + quoted(dir / "start" / "nonsingular_solutions") +
                         " --target-parameters " + quoted(target_parameters));
  ASSERT_EQ(moved.exit_code, 0) << moved.output;
  CliRun direct = run_sixbar("solve-system " + quoted(system) + " --out " + quoted(dir / "direct") + " --parameters " +
                          quoted(target_parameters));
  ASSERT_EQ(direct.exit_code, 0) << direct.output;

  auto a = sixbar::io::read_solutions_text(dir / "moved" / "nonsingular_solutions", 2);
  auto b = sixbar::io::read_solutions_text(dir / "direct" / "nonsingular_solutions", 2);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  const Complex pa(-1.5, 0.75), pb(0.3, -2);
  for (const auto& x : a) {
    EXPECT_LT(std::abs(x[0] * x[0] + x[1] * x[1] - pa), 1e-12);
    EXPECT_LT(std::abs(x[0] * x[1] - pb), 1e-12);
    double nearest = 1e300;
    for (const auto& y : b) nearest = std::min(nearest, std::abs(x[0] - y[0]) + std::abs(x[1] - y[1]));
    EXPECT_LT(nearest, 1e-10);
  }
  std::ifstream summary_file(dir / "moved" / "summary.json");
  Json summary = Json::parse(summary_file);
  EXPECT_EQ(summary["start"], "parameter_homotopy");
  EXPECT_EQ(summary["paths"], 4);
}

struct BadCase {
  const char* name;
  const char* system;      // file text, or "" for katsura-3
  const char* extra_file;  // written as extra.txt when not empty
  const char* flags;       // "EXTRA" is replaced by the path of extra.txt
  const char* message;     // part of the error
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class SolveSystemCliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(SolveSystemCliBadInput, ExitsWithCode2AndSaysWhy) {
  const BadCase& c = GetParam();
  const fs::path dir = scratch(c.name);
  const fs::path system = std::string(c.system).empty() ? kSystems / "katsura-3.input"
                                                        : write_file(dir / "system.input", c.system);
  std::string flags = c.flags;
  if (std::string(c.extra_file).size()) {
    const fs::path extra = write_file(dir / "extra.txt", c.extra_file);
    for (std::size_t at; (at = flags.find("EXTRA")) != std::string::npos;) flags.replace(at, 5, quoted(extra));
  }
  CliRun run = run_sixbar("solve-system " + quoted(system) + " --out " + quoted(dir / "out") + " " + flags);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, c.message)) << run.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SolveSystemCliBadInput,
    ::testing::Values(
        BadCase{"malformed", "INPUT\nvariable_group x;\nfunction f;\nf = x + ;\nEND;\n", "", "",
                "line 4, column 9: expected a number"},
        BadCase{"non_square", "INPUT\nvariable_group x, y, z;\nfunction f, g;\nf = x; g = y*z;\nEND;\n", "", "",
                "not square: 2 functions in 3 variables"},
        BadCase{"nan_parameter", kCircleHyperbola, "nan 0\n1 0\n", "--parameters EXTRA", "not a finite number"},
        BadCase{"inf_parameter", kCircleHyperbola, "1 inf\n1 0\n", "--parameters EXTRA", "not a finite number"},
        BadCase{"parameter_count", kCircleHyperbola, "1 0\n", "--parameters EXTRA", "expected 2 parameter values"},
        BadCase{"no_parameter_value", "INPUT\nvariable_group x;\nparameter p;\nfunction f;\nf = x - p;\nEND;\n", "", "",
                "parameter 'p' has no value"},
        BadCase{"parameters_without_any", "", "1 0\n", "--parameters EXTRA", "declares no parameters"},
        BadCase{"start_without_solutions", kCircleHyperbola, "2 0\n0.5 0\n", "--start-parameters EXTRA",
                "needs both --start-parameters and --start-solutions"},
        BadCase{"short_start_solutions", kCircleHyperbola, "2\n\n1 0\n1 0\n\n", "--start-parameters EXTRA --start-solutions EXTRA",
                "announces 2 solutions"},
        BadCase{"rational_total_degree", "INPUT\nvariable_group x;\nfunction f;\nf = 1/x - 2;\nEND;\n", "", "",
                "no total-degree start system"},
        BadCase{"missing_file", kCircleHyperbola, "", "--parameters /nonexistent/params", "cannot open"},
        BadCase{"bad_threads", "", "", "--threads -3", "--threads: '-3' is not a thread count"}),
    [](const auto& case_info) { return std::string(case_info.param.name); });

}  // namespace

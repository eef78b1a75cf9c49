// `sixbar analyze` run as a user would: the built binary on the shipped example (a planted 11-point
// mechanism, docs/mechanism.md) and on one bad input per kind of mistake.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using Result = sixbar::test::CommandRun;
Result sixbar(const std::string& arguments) { return sixbar::test::run_sixbar(arguments); }
using Json = nlohmann::json;

fs::path scratch(const std::string& name) { return sixbar::test::scratch_dir("sixbar_analyze_cli_test", name); }

std::string example(const std::string& file) { return std::string(SIXBAR_SOURCE_DIR) + "/examples/" + file; }

std::string write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  std::string quoted = (dir / name).string();
  quoted.insert(quoted.begin(), '\'');
  quoted.push_back('\'');
  return quoted;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const char* kGoodLinkage =
    R"({"C": [0.3, 0.2], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [0.9, 1.4], "H": [1.5, 1.2]})";

TEST(AnalyzeCli, PlantedExampleIsAnElevenPointMechanism) {
  const fs::path out = scratch("example");
  const Result r = sixbar("analyze '" + example("linkage.json") + "' --tasks '" + example("tasks.json") +
                          "' --out '" + out.string() + "' --phi 1.0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json a = Json::parse(slurp(out / "analysis.json"));
  EXPECT_TRUE(a.at("crank_fully_rotates").get<bool>());
  EXPECT_EQ(a.at("task_points_reached").get<int>(), 11);
  for (const char* d : {"circuit", "branch", "order"}) EXPECT_FALSE(a.at("defects").at(d).get<bool>()) << d;
  EXPECT_LT(a.at("structural_error").get<double>(), 1e-9);
  const double tmin = a.at("transmission_angle").at("min"), tmax = a.at("transmission_angle").at("max");
  EXPECT_GE(tmin, 0.0);
  EXPECT_LE(tmin, tmax);
  EXPECT_LE(tmax, 3.1415926536);
  ASSERT_FALSE(a.at("branches").empty());
  for (const Json& b : a.at("branches")) {
    EXPECT_EQ(b.at("phi").size(), b.at("psi").size());
    EXPECT_GE(b.at("phi").size(), 2u);
  }
  // Every task position lies on the working branch.
  const int working = a.at("working_branch");
  for (const Json& t : a.at("tasks")) EXPECT_EQ(t.at("branch").get<int>(), working);
  for (const char* svg : {"linkage.svg", "input_output.svg"}) {
    const std::string text = slurp(out / svg);
    EXPECT_TRUE(contains(text, "<svg")) << svg;
    EXPECT_TRUE(contains(text, "</svg>")) << svg;
  }
  EXPECT_TRUE(contains(slurp(out / "linkage.svg"), "input"));
}

TEST(AnalyzeCli, WithoutTasksThereIsNoStructuralError) {
  const fs::path out = scratch("no_tasks");
  const std::string linkage = write(out, "linkage.json", kGoodLinkage);
  const Result r = sixbar("analyze " + linkage + " --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json a = Json::parse(slurp(out / "analysis.json"));
  EXPECT_FALSE(a.contains("structural_error"));
  EXPECT_TRUE(a.at("task_points_reached").is_null());
  EXPECT_TRUE(a.at("crank_fully_rotates").is_boolean());
}

struct BadCase {
  const char* name;
  const char* linkage;  // nullptr: the good one
  const char* tasks;    // nullptr: no tasks
  const char* expected_message;
};

TEST(AnalyzeCli, BadInputGetsAClearError) {
  const BadCase cases[] = {
      {"coincident joints", R"({"C": [0.3, 0.2], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [1.2, 0.8], "H": [1.5, 1.2]})",
       nullptr, "link DG has zero length"},
      {"zero crank", R"({"C": [0, 0], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [0.9, 1.4], "H": [1.5, 1.2]})", nullptr,
       "crank AC has zero length"},
      {"collinear output link", R"({"C": [0.3, 0.2], "D": [1.2, 0.8], "F": [1.4, 1.6], "G": [0.9, 1.4], "H": [1.5, 1.2]})",
       nullptr, "link BDF is collinear"},
      {"collinear coupler", R"({"C": [0.3, 0.2], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [0.9, 1.4], "H": [0.6, 0.8]})",
       nullptr, "link CGH is collinear"},
      {"missing joint", R"({"C": [0.3, 0.2], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [0.9, 1.4]})", nullptr,
       "missing field 'H'"},
      {"overflowing coordinate", R"({"C": [0.3, 1e999], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [0.9, 1.4], "H": [1.5, 1.2]})",
       nullptr, "not a finite number"},
      {"NaN as a string", R"({"C": [0.3, "NaN"], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [0.9, 1.4], "H": [1.5, 1.2]})",
       nullptr, "C[1]: expected a number"},
      {"NaN literal", R"({"C": [NaN, 0.2], "D": [1.2, 0.8], "F": [1.6, 0.1], "G": [0.9, 1.4], "H": [1.5, 1.2]})",
       nullptr, "malformed JSON"},
      {"ten tasks", nullptr, R"({"phi": [0,1,2,3,4,5,6,7,8,9], "psi": [0,1,2,3,4,5,6,7,8,9]})",
       "expected 11 task positions, found 10"},
      {"tasks not from zero", nullptr, R"({"phi": [0.1,1,2,3,4,5,6,7,8,9,10], "psi": [0,1,2,3,4,5,6,7,8,9,10]})",
       "must be (0, 0)"},
      {"task NaN", nullptr, R"({"phi": [0,1,2,3,4,5,6,7,8,9,10], "psi": [0,1,2,3,4,5,6,7,8,9,"nan"]})",
       "psi[10]: expected a number"},
  };
  for (const BadCase& c : cases) {
    const fs::path dir = scratch("bad");
    std::string args = "analyze " + write(dir, "linkage.json", c.linkage ? c.linkage : kGoodLinkage);
    if (c.tasks) args += " --tasks " + write(dir, "tasks.json", c.tasks);
    args += " --out '" + (dir / "out").string() + "'";
    const Result r = sixbar(args);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_TRUE(contains(r.output, c.expected_message)) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "analysis.json")) << c.name;
  }
  const fs::path dir = scratch("phi");
  const Result r = sixbar("analyze " + write(dir, "linkage.json", kGoodLinkage) + " --phi nan --out '" +
                          (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--phi")) << r.output;
}

// With a target joint function the structural error is max |psi(phi) - (f(phi_start + phi) - f(phi_start))|
// over the working branch's samples, which analysis.json lists: recompute it from them.
TEST(AnalyzeCli, StructuralErrorAgainstATargetFunction) {
  const fs::path out = scratch("functions");
  const char* functions = R"({"joints": {
      "A": {"order": 1, "constant": 0.0, "cos": [0.0], "sin": [0.0]},
      "B": {"order": 1, "constant": 0.0, "cos": [0.0], "sin": [0.0]},
      "C": {"order": 1, "constant": 0.0, "cos": [0.0], "sin": [0.0]},
      "D": {"order": 1, "constant": 0.2, "cos": [0.1], "sin": [0.3]}}})";
  const std::string file = write(out, "functions.json", functions);
  const Result r = sixbar("analyze '" + example("linkage.json") + "' --functions " + file +
                          " --joint D --phi-start 0.5 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json a = Json::parse(slurp(out / "analysis.json"));
  const Json& w = a.at("branches").at(a.at("working_branch").get<std::size_t>());
  auto f = [](double phi) { return 0.2 + 0.1 * std::cos(phi) + 0.3 * std::sin(phi); };
  double worst = 0;
  for (std::size_t k = 0; k < w.at("phi").size(); ++k) {
    const double phi = w.at("phi")[k], psi = w.at("psi")[k];
    worst = std::max(worst, std::abs(std::remainder(psi - (f(0.5 + phi) - f(0.5)), 2 * 3.141592653589793)));
  }
  EXPECT_NEAR(a.at("structural_error").get<double>(), worst, 1e-12);
  EXPECT_GT(worst, 0.01);  // the example was not made for this target
  // The 11 task positions came from the target, equally spaced from phi_start.
  ASSERT_EQ(a.at("tasks").size(), 11u);
  EXPECT_NEAR(a.at("tasks")[3].at("phi").get<double>(), 2 * 3.141592653589793 * 3 / 11, 1e-12);
  EXPECT_NEAR(a.at("tasks")[3].at("psi").get<double>(), f(0.5 + 2 * 3.141592653589793 * 3 / 11) - f(0.5), 1e-12);

  const Result bad = sixbar("analyze '" + example("linkage.json") + "' --functions " + file + " --joint E --out '" +
                            out.string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.output, "--joint")) << bad.output;
}

}  // namespace

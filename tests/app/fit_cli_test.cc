// `sixbar fit` run as a user would: the built binary on good and bad motion files.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using CommandRun = sixbar::test::CommandRun;
using sixbar::test::run_sixbar;
using Json = nlohmann::json;

fs::path scratch(const std::string& name) { return sixbar::test::scratch_dir("sixbar_fit_cli_test", name); }

Json magpie() {
  std::ifstream in(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json");
  return Json::parse(in);
}

Json paper_tables() {
  std::ifstream in(std::string(SIXBAR_SOURCE_DIR) + "/tests/data/magpie-paper-tables.json");
  return Json::parse(in);
}

fs::path write_motion(const fs::path& dir, const std::string& text) {
  const fs::path path = dir / "motion.json";
  std::ofstream(path) << text;
  return path;
}

// Removes this process's scratch folder when the suite ends.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(fs::temp_directory_path() / ("sixbar_fit_cli_test_" + std::to_string(getpid())), ignored);
  }
};
[[maybe_unused]] ::testing::Environment* const scratch_cleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FitCli, BuiltInMagpieReproducesTable2AndWritesEveryOutput) {
  const fs::path out = scratch("magpie") / "out";
  const CommandRun run = run_sixbar("fit --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "n = 252 discretized points")) << run.output;
  EXPECT_TRUE(contains(run.output, "psi_A: order 4, 252 samples, RMS residual")) << run.output;
  EXPECT_TRUE(contains(run.output, "psi_D: order 6, 24 samples, RMS residual")) << run.output;
  EXPECT_TRUE(contains(run.output, "wingtip")) << run.output;
  EXPECT_FALSE(contains(run.output, "nan")) << run.output;

  std::ifstream functions_in(out / "functions.json");
  const Json functions = Json::parse(functions_in);
  const Json table2 = paper_tables()["table2"];
  for (const char* joint : {"A", "B", "C", "D"}) {
    const Json& f = functions["joints"][joint];
    const Json& printed = table2[joint];
    const double tolerance = std::string(joint) == "D" ? 1e-6 : 0.015;  // docs/equations.md §1
    ASSERT_EQ(f["order"], printed["order"]) << joint;
    EXPECT_NEAR(f["constant"].get<double>(), printed["constant"].get<double>(), tolerance) << joint;
    for (std::size_t m = 0; m < printed["cos"].size(); ++m) {
      EXPECT_NEAR(f["cos"][m].get<double>(), printed["cos"][m].get<double>(), tolerance) << joint << m;
      EXPECT_NEAR(f["sin"][m].get<double>(), printed["sin"][m].get<double>(), tolerance) << joint << m;
    }
  }

  const std::string csv = read_text(out / "samples.csv");
  EXPECT_EQ(csv.rfind("joint,k,phi,sample,fit\n", 0), 0u);
  std::size_t lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1u + 3 * 252 + 24);
  for (const char* figure : {"wrist_path.svg", "joint_functions.svg"}) {
    const std::string svg = read_text(out / figure);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << figure;
    EXPECT_TRUE(contains(svg, "</svg>")) << figure;
    EXPECT_FALSE(contains(svg, "nan")) << figure;
  }
}

TEST(FitCli, MotionFileOptionIsRead) {
  const fs::path dir = scratch("plus_branch");
  Json m = magpie();
  m["branch"] = "plus";
  m["orders"]["C"] = 3;
  const CommandRun run = run_sixbar("fit --motion '" + write_motion(dir, m.dump()).string() + "' --out '" +
                             (dir / "out").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "branch plus")) << run.output;
  std::ifstream in(dir / "out" / "functions.json");
  EXPECT_EQ(Json::parse(in)["joints"]["C"]["order"], 3);
}

// Runs `sixbar fit` on `text` and checks: exit code 2, one clear error naming the item, nothing written.
std::string expect_refused(const std::string& name, const std::string& text, const std::string& message) {
  const fs::path dir = scratch(name);
  const fs::path motion = write_motion(dir, text);
  const CommandRun run = run_sixbar("fit --motion '" + motion.string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(run.exit_code, 2) << name << ": " << run.output;
  EXPECT_TRUE(contains(run.output, "sixbar: error: " + motion.string() + ": " + message)) << name << ": " << run.output;
  EXPECT_FALSE(contains(run.output, "nan")) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "functions.json")) << name;
  return run.output;
}

TEST(FitCli, MalformedJsonIsRefusedWithItsPosition) {
  expect_refused("malformed", "{\"chain\": {\"type\": \"TRR\"]}", "line 1, column 25: malformed JSON");
}

TEST(FitCli, MissingFieldIsRefused) {
  Json m = magpie();
  m.erase("wrist");
  expect_refused("missing", m.dump(), "missing field 'wrist'");
}

TEST(FitCli, MistypedFieldIsRefused) {
  Json m = magpie();
  m["chain"]["l3"] = "long";
  expect_refused("mistyped", m.dump(), "chain.l3: expected a number, found string");
}

TEST(FitCli, InfinityIsRefused) {
  std::string text = magpie().dump(2);
  text.replace(text.find("2.24"), 4, "1e999");
  const std::string output = expect_refused("infinity", text, "line ");
  EXPECT_TRUE(contains(output, ", column 7: number 1e999 is not a finite number")) << output;
}

TEST(FitCli, FewerThanThreeWristPointsAreRefused) {
  Json m = magpie();
  m["wrist"] = Json::parse("[[1, 0, 1], [2, 0, 1]]");
  m.erase("wingtip");
  expect_refused("two_points", m.dump(), "wrist: a closed path needs at least 3 points, found 2");
}

TEST(FitCli, ConsecutiveDuplicatePointsAreRefused) {
  Json m = magpie();
  m["wrist"][2] = m["wrist"][1];
  expect_refused("duplicate", m.dump(), "wrist[2]: repeats wrist[1]");
}

TEST(FitCli, WristPointOutOfReachIsRefused) {
  Json m = magpie();
  m["wrist"][6] = {5, 0, 0};
  expect_refused("out_of_reach", m.dump(),
                 "wrist[6]: point (5, 0, 0) is out of reach: its distance from the shoulder is 5, the chain "
                 "reaches [|l1 - l2|, l1 + l2] = [0.5, 4.1]");
}

TEST(FitCli, WristPointOnTheYAxisIsRefused) {
  Json m = magpie();
  m["wrist"][0] = {0, 1.5, 0};
  expect_refused("y_axis", m.dump(), "wrist[0]: point (0, 1.5, 0) lies on the y-axis");
}

TEST(FitCli, NonPositiveLengthIsRefused) {
  Json m = magpie();
  m["chain"]["l1"] = -1.8;
  expect_refused("length", m.dump(), "chain.l1: must be positive, found -1.8");
}

TEST(FitCli, NonPositiveSpacingIsRefused) {
  Json m = magpie();
  m["spacing"] = 0;
  expect_refused("spacing", m.dump(), "spacing: must be positive, found 0");
}

TEST(FitCli, SegmentThroughTheYAxisIsRefused) {
  Json m = magpie();
  m["wrist"] = Json::parse("[[1, 1, 0], [-1, 1, 0], [2, 0, 1]]");
  m.erase("wingtip");
  expect_refused("segment", m.dump(), "wrist: the segment from wrist[0] to wrist[1] passes through (0, 1, 0)");
}

TEST(FitCli, MissingMotionFileIsRefused) {
  const CommandRun run = run_sixbar("fit --motion does-not-exist.json --out " + (scratch("absent") / "out").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.output, "sixbar: error: does-not-exist.json: cannot open file")) << run.output;
}

TEST(FitCli, OutputFolderThatIsAFileIsRefused) {
  const fs::path dir = scratch("out_is_file");
  std::ofstream(dir / "taken") << "x";
  const CommandRun run = run_sixbar("fit --out '" + (dir / "taken").string() + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, "taken: cannot write the output folder: it is a file")) << run.output;
}

// The distances printed in the "with f_A..f_D" column after `heading`, one per wingtip point.
std::vector<double> printed_wingtip_distances(const std::string& output, const std::string& heading) {
  std::vector<double> distances;
  std::istringstream lines(output.substr(output.find(heading)));
  std::string line;
  std::getline(lines, line);  // the heading
  std::getline(lines, line);  // the column titles
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    int i;
    double phi, out_of_plane, best, fitted;
    if (!(fields >> i >> phi >> out_of_plane >> best >> fitted)) break;
    distances.push_back(fitted);
  }
  return distances;
}

TEST(FitCli, WristAngleAutoFitsPsiDToTheWingtipAndPrintsBothChoices) {
  const fs::path out = scratch("wrist_auto") / "out";
  const CommandRun run = run_sixbar("fit --wrist-angle auto --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "psi_D: order 6, 8 samples")) << run.output;
  const auto table = printed_wingtip_distances(run.output, "psi_D from Table 3");
  const auto automatic = printed_wingtip_distances(run.output, "psi_D from the wingtip points");
  ASSERT_EQ(table.size(), 8u) << run.output;
  ASSERT_EQ(automatic.size(), 8u) << run.output;
  // 8 points for 13 coefficients: the series passes through each nearest angle (docs/kinematics.md).
  for (std::size_t i = 0; i < 8; ++i) EXPECT_LE(automatic[i], table[i] + 0.0005) << i;  // printed to 3 decimals

  // samples.csv holds psi_D's 8 wingtip samples, each on the fitted series; functions.json the new f_D.
  std::ifstream csv(out / "samples.csv");
  std::string line;
  int d_rows = 0;
  while (std::getline(csv, line)) {
    if (line.rfind("D,", 0) != 0) continue;
    ++d_rows;
    std::istringstream fields(line.substr(2));
    double k, phi, sample, fit;
    char comma;
    fields >> k >> comma >> phi >> comma >> sample >> comma >> fit;
    EXPECT_NEAR(sample, fit, 1e-7) << line;
  }
  EXPECT_EQ(d_rows, 8);
  std::ifstream functions_in(out / "functions.json");
  const Json d = Json::parse(functions_in)["joints"]["D"];
  EXPECT_EQ(d["order"], 6);
  EXPECT_GT(std::abs(d["constant"].get<double>() - paper_tables()["table2"]["D"]["constant"].get<double>()), 0.01);
}

TEST(FitCli, WristAngleTableIsTheDefault) {
  const fs::path dir = scratch("wrist_table");
  const CommandRun plain = run_sixbar("fit --out '" + (dir / "plain").string() + "'");
  const CommandRun table = run_sixbar("fit --wrist-angle table --out '" + (dir / "table").string() + "'");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_EQ(read_text(dir / "plain" / "functions.json"), read_text(dir / "table" / "functions.json"));
  EXPECT_FALSE(contains(table.output, "--wrist-angle auto")) << table.output;
}

TEST(FitCli, WristAngleAutoWithoutWingtipPointsIsRefused) {
  const fs::path dir = scratch("wrist_auto_no_wingtip");
  Json m = magpie();
  m.erase("wingtip");
  const fs::path motion = write_motion(dir, m.dump());
  const CommandRun run = run_sixbar("fit --wrist-angle auto --motion '" + motion.string() + "' --out '" +
                                    (dir / "out").string() + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, motion.string() + ": wingtip: --wrist-angle auto needs")) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "functions.json"));
}

TEST(FitCli, UnknownWristAngleChoiceIsRefused) {
  const CommandRun run = run_sixbar("fit --wrist-angle hand --out '" + (scratch("wrist_bad") / "out").string() + "'");
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "--wrist-angle")) << run.output;
}

}  // namespace

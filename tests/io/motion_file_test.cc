#include "io/motion_file.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "io/functions_file.h"

namespace sixbar::io {
namespace {

namespace fs = std::filesystem;

Json magpie_json() { return load_json_file(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json"); }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// The message of parsing `json` as a motion named "m.json".
std::string motion_error(const Json& json) {
  return error_of([&] { parse_motion(json, "m.json"); });
}

// The message of the first stage on `json`, a valid motion file named "m.json" (the reach of its points).
std::string first_stage_error(const Json& json) {
  const trajectory::Motion m = parse_motion(json, "m.json");
  return error_of([&] { throw_if_failed(trajectory::fit_joint_functions(m), m, "m.json"); });
}

// Removes this process's scratch folder when the suite ends.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(fs::temp_directory_path() / ("sixbar_motion_file_test_" + std::to_string(getpid())), ignored);
  }
};
[[maybe_unused]] ::testing::Environment* const scratch_cleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("sixbar_motion_file_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(MotionFile, ReadsTheBuiltInMagpie) {
  const trajectory::Motion m = read_motion_file(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json");
  EXPECT_EQ(m.chain.l1, 1.8);
  EXPECT_EQ(m.chain.l2, 2.3);
  EXPECT_EQ(m.chain.l3, 7.6);
  ASSERT_EQ(m.wrist.size(), 8u);
  EXPECT_EQ(m.wrist[2], Eigen::Vector3d(3.37, -0.61, -0.24));  // Table 1, W_3
  EXPECT_EQ(m.wingtip.size(), 8u);
  EXPECT_EQ(m.spacing, 0.05);
  EXPECT_EQ(m.branch, kinematics::IkBranch::kMinus);
  EXPECT_EQ(m.orders.A, 4);
  EXPECT_EQ(m.orders.C, 2);
  EXPECT_EQ(m.orders.D, 6);
  EXPECT_EQ(m.wrist_angle.psi_D.size(), 24u);
}

TEST(MotionFile, WriteThenReadGivesTheSameMotion) {
  trajectory::Motion m = parse_motion(magpie_json(), "magpie");
  m.branch = kinematics::IkBranch::kPlus;
  m.orders.B = 7;
  const fs::path path = temp_file("round_trip.json", "");
  write_motion_file(path, m);
  const trajectory::Motion back = read_motion_file(path);
  EXPECT_EQ(back.wrist, m.wrist);
  EXPECT_EQ(back.wingtip, m.wingtip);
  EXPECT_EQ(back.branch, m.branch);
  EXPECT_EQ(back.orders.B, 7);
  EXPECT_EQ(back.wrist_angle.phi, m.wrist_angle.phi);
}

TEST(MotionFile, MalformedJsonNamesTheFileAndPosition) {
  const fs::path path = temp_file("malformed.json", "{\n  \"chain\": {\"type\": \"TRR\",\n  \"l1\": 1.8,,\n}\n");
  const std::string msg = error_of([&] { read_motion_file(path); });
  EXPECT_TRUE(contains(msg, "malformed.json: line 3, column")) << msg;
  EXPECT_TRUE(contains(msg, "malformed JSON")) << msg;
}

TEST(MotionFile, MissingFieldIsNamed) {
  Json j = magpie_json();
  j["chain"].erase("l2");
  EXPECT_EQ(motion_error(j), "m.json: chain: missing field 'l2'");
  j = magpie_json();
  j.erase("wrist_angle");
  EXPECT_EQ(motion_error(j), "m.json: missing field 'wrist_angle'");
}

TEST(MotionFile, MistypedFieldIsNamed) {
  Json j = magpie_json();
  j["wrist"][1][2] = "high";
  EXPECT_EQ(motion_error(j), "m.json: wrist[1][2]: expected a number, found string");
  j = magpie_json();
  j["spacing"] = "fine";
  EXPECT_EQ(motion_error(j), "m.json: spacing: expected a number, found string");
  j = magpie_json();
  j["wrist"][0] = {1, 2};
  EXPECT_EQ(motion_error(j), "m.json: wrist[0]: expected 3 entries, found 2");
  j = magpie_json();
  j["orders"]["C"] = 2.5;
  EXPECT_EQ(motion_error(j), "m.json: orders.C: expected an integer, found number");
}

TEST(MotionFile, OverflowingNumberInAFileIsRefusedWithItsPosition) {
  // JSON has no NaN or infinity literal; 1e999 is how a file spells infinity.
  std::string text = magpie_json().dump(2);
  const std::size_t at = text.find("3.37");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 4, "1e999");
  const fs::path path = temp_file("overflow.json", text);
  const std::string msg = error_of([&] { read_motion_file(path); });
  EXPECT_TRUE(contains(msg, "overflow.json: line ")) << msg;
  EXPECT_TRUE(contains(msg, "number 1e999 is not a finite number")) << msg;
}

TEST(MotionFile, InfinityAndNaNAreRefused) {
  const Json inf = std::numeric_limits<double>::infinity();
  Json m = magpie_json();
  m["wrist"][1][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(motion_error(m), "m.json: wrist[1][1]: not a finite number");
  m = magpie_json();
  m["wrist"][3][0] = inf;
  EXPECT_EQ(motion_error(m), "m.json: wrist[3][0]: not a finite number");
  m = magpie_json();
  m["wrist_angle"]["psi_D"][5] = inf;
  EXPECT_EQ(motion_error(m), "m.json: wrist_angle.psi_D[5]: not a finite number");
  m = magpie_json();
  m["chain"]["l1"] = inf;
  EXPECT_EQ(motion_error(m), "m.json: chain.l1: not a finite number");
}

TEST(MotionFile, FewerThanThreeWristPointsAreRefused) {
  Json j = magpie_json();
  j["wrist"] = Json::parse("[[1, 0, 1], [2, 0, 1]]");
  j.erase("wingtip");
  EXPECT_EQ(motion_error(j), "m.json: wrist: a closed path needs at least 3 points, found 2");
}

TEST(MotionFile, ConsecutiveDuplicatePointsAreRefused) {
  Json j = magpie_json();
  j["wrist"][4] = j["wrist"][3];
  const std::string msg = motion_error(j);
  EXPECT_TRUE(contains(msg, "m.json: wrist[4]: repeats wrist[3] (2.98, -0.3, -1.18)")) << msg;
  EXPECT_TRUE(contains(msg, "zero-length segment")) << msg;
  // Closing the path by repeating the first point is the same mistake.
  j = magpie_json();
  j["wrist"].push_back(j["wrist"][0]);
  j.erase("wingtip");
  EXPECT_TRUE(contains(motion_error(j), "m.json: wrist[0]: repeats wrist[8]")) << motion_error(j);
}

TEST(MotionFile, WristPointOutOfReachSaysWhereAndWhatTheChainReaches) {
  Json j = magpie_json();
  j["wrist"][2] = {3, 0, 4};
  EXPECT_EQ(first_stage_error(j),
            "m.json: wrist[2]: point (3, 0, 4) is out of reach: its distance from the shoulder is 5, the chain "
            "reaches [|l1 - l2|, l1 + l2] = [0.5, 4.1]");
  j["wrist"][2] = {0.2, 0.1, 0};  // inside the inner sphere
  EXPECT_TRUE(contains(first_stage_error(j), "wrist[2]: point (0.2, 0.1, 0) is out of reach")) << first_stage_error(j);
}

TEST(MotionFile, WristPointOnTheYAxisIsRefused) {
  Json j = magpie_json();
  j["wrist"][5] = {0, 2, 0};
  EXPECT_EQ(first_stage_error(j),
            "m.json: wrist[5]: point (0, 2, 0) lies on the y-axis (x = z = 0), where psi_A is undefined "
            "(paper eq. 12)");
}

TEST(MotionFile, NonPositiveLengthsAreRefused) {
  for (const char* name : {"l1", "l2", "l3"}) {
    Json j = magpie_json();
    j["chain"][name] = 0;
    EXPECT_EQ(motion_error(j), std::string("m.json: chain.") + name + ": must be positive, found 0");
    j["chain"][name] = -1.5;
    EXPECT_EQ(motion_error(j), std::string("m.json: chain.") + name + ": must be positive, found -1.5");
  }
}

TEST(MotionFile, NonPositiveOrTinySpacingIsRefused) {
  Json j = magpie_json();
  j["spacing"] = 0;
  EXPECT_EQ(motion_error(j), "m.json: spacing: must be positive, found 0");
  j["spacing"] = -0.05;
  EXPECT_EQ(motion_error(j), "m.json: spacing: must be positive, found -0.05");
  j["spacing"] = 1e-9;
  EXPECT_TRUE(contains(motion_error(j), "m.json: spacing: 1e-09 would discretize")) << motion_error(j);
}

TEST(MotionFile, OtherInconsistenciesAreNamed) {
  Json j = magpie_json();
  j["chain"]["type"] = "RRR";
  EXPECT_EQ(motion_error(j), "m.json: chain.type: only \"TRR\" is supported, found \"RRR\"");
  j = magpie_json();
  j["branch"] = "left";
  EXPECT_EQ(motion_error(j), "m.json: branch: expected \"minus\" or \"plus\", found \"left\"");
  j = magpie_json();
  j["spaceing"] = 0.1;
  EXPECT_EQ(motion_error(j), "m.json: unknown field 'spaceing'");
  j = magpie_json();
  j["wingtip"].erase(7);
  EXPECT_EQ(motion_error(j), "m.json: wingtip: expected one point per wrist point (8), found 7");
  j = magpie_json();
  j["wrist_angle"]["phi"][3] = 0.8;
  EXPECT_TRUE(contains(motion_error(j), "m.json: wrist_angle.phi[3]: expected 0.785398")) << motion_error(j);
  j = magpie_json();
  j["orders"]["D"] = 12;
  EXPECT_TRUE(contains(motion_error(j), "24 samples cannot determine a Fourier series of order 12")) << motion_error(j);
  j = magpie_json();
  j["orders"]["A"] = -1;
  EXPECT_EQ(motion_error(j), "m.json: orders.A: must be between 0 and 100, found -1");
}

TEST(MotionFile, StageFailureBetweenReachablePointsNamesTheSegment) {
  trajectory::Motion m = parse_motion(magpie_json(), "m.json");
  m.wrist = {{1, 1, 0}, {-1, 1, 0}, {2, 0, 1}};  // P_21 = (0, 1, 0) on the y-axis
  const trajectory::JointFunctionFit fit = trajectory::fit_joint_functions(m);
  const std::string msg = error_of([&] { throw_if_failed(fit, m, "m.json"); });
  EXPECT_TRUE(contains(msg, "m.json: wrist: the segment from wrist[0] to wrist[1] passes through (0, 1, 0) (P_21)"))
      << msg;
  EXPECT_TRUE(contains(msg, "on the y-axis")) << msg;
}

TEST(MotionFile, PathWindingAroundTheYAxisIsNamed) {
  trajectory::Motion m = parse_motion(magpie_json(), "m.json");
  m.wrist = {{2, 0, 0}, {0, 0, -2}, {-2, 0, 0}, {0, 0, 2}};
  const trajectory::JointFunctionFit fit = trajectory::fit_joint_functions(m);
  const std::string msg = error_of([&] { throw_if_failed(fit, m, "m.json"); });
  EXPECT_TRUE(contains(msg, "m.json: wrist: psi_A jumps by")) << msg;
  EXPECT_TRUE(contains(msg, "winds around the y-axis")) << msg;
}

TEST(FunctionsFile, WriteThenReadGivesTheSameFunctions) {
  trajectory::JointFunctions f;
  f.psi_A = trajectory::FourierSeries(-0.4, {0.1, 0.2}, {0.3, -0.4});
  f.psi_D = trajectory::FourierSeries(0.5, {1e-7}, {-2.0});
  const fs::path path = temp_file("functions.json", "");
  write_functions_file(path, f);
  const trajectory::JointFunctions back = read_functions_file(path);
  for (trajectory::Joint j : trajectory::kJoints) {
    EXPECT_EQ(back[j].constant(), f[j].constant());
    EXPECT_EQ(back[j].a(), f[j].a());
    EXPECT_EQ(back[j].b(), f[j].b());
  }
  // The documented shape.
  const Json j = load_json_file(path);
  EXPECT_EQ(j["joints"]["A"]["order"], 2);
  EXPECT_EQ(j["joints"]["A"]["cos"][1], 0.2);
  EXPECT_EQ(j["joints"]["B"]["order"], 0);
}

TEST(FunctionsFile, InconsistentOrderIsNamed) {
  const Json j = Json::parse(R"({"joints": {"A": {"order": 2, "constant": 0, "cos": [1], "sin": [1, 2]}}})");
  EXPECT_EQ(error_of([&] { parse_functions(j, "f.json"); }), "f.json: joints.A.cos: expected 2 entries, found 1");
  const Json k = Json::parse(R"({"joints": {}})");
  EXPECT_EQ(error_of([&] { parse_functions(k, "f.json"); }), "f.json: joints: missing field 'A'");
}

}  // namespace
}  // namespace sixbar::io

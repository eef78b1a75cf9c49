// `sixbar device` and `sixbar simulate` run as a user would: four planted generators (written in the
// schema of docs/generator-file.md, with the magpie's fitted functions as their targets) packaged and
// simulated, the DXF read back by an independent reader (ezdxf), and bad input of each kind refused.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "io/generator_file.h"
#include "io/motion_file.h"
#include "mechanism/function_analysis.h"
#include "support/planting.h"
#include "trajectory/joint_function_fit.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using sixbar::trajectory::Joint;
using Result = sixbar::test::CommandRun;
Result sixbar(const std::string& arguments) { return sixbar::test::run_sixbar(arguments); }
fs::path scratch(const std::string& name) { return sixbar::test::scratch_dir("sixbar_device_cli_test", name); }

using sixbar::test::shell_quoted;
std::string magpie() { return std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json"; }
std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A planted generator for joint j (seed 100 + j) in a generator file whose target is the magpie's f_j.
sixbar::io::GeneratorFile planted_file(Joint j, const sixbar::trajectory::JointFunctions& functions) {
  std::mt19937_64 rng(100 + static_cast<unsigned>(j));
  const auto planted = sixbar::mechanism::plant_task(rng);
  sixbar::io::GeneratorFile g;
  g.joint = j;
  const auto& l = planted->linkage;
  g.linkage = {l.C, l.D, l.F, l.G, l.H};
  g.phi_start = 0.4 + 1.3 * static_cast<int>(j);
  g.psi_start = functions[j].value(g.phi_start);
  g.target = functions[j];
  g.tasks.phi.assign(planted->tasks.phi.begin(), planted->tasks.phi.end());
  g.tasks.psi.assign(planted->tasks.psi.begin(), planted->tasks.psi.end());
  g.crank_fully_rotates = true;
  g.k = 11;
  g.transmission_min = planted->analysis.transmission.min;
  g.transmission_max = planted->analysis.transmission.max;
  g.link_length_ratio = planted->analysis.link_length_ratio;
  return g;
}

// Writes the four generator files into `dir` and returns the --generators list.
std::string write_generators(const fs::path& dir) {
  const auto motion = sixbar::io::read_motion_file(magpie());
  const auto fit = sixbar::trajectory::fit_joint_functions(motion);
  std::string list;
  for (Joint j : sixbar::trajectory::kJoints) {
    const fs::path file = dir / (std::string(1, sixbar::trajectory::joint_letter(j)) + ".json");
    sixbar::io::write_generator_file(file, planted_file(j, fit.functions));
    if (!list.empty()) list += ",";
    list += file.string();
  }
  return list;
}

Result run_device(const fs::path& dir, const std::string& generators, const std::string& extra = "") {
  return sixbar("device --motion " + shell_quoted(magpie()) + " --generators '" + generators + "' --min-transmission 0 --out " +
                shell_quoted(dir / "device") + " " + extra);
}

TEST(DeviceCli, PackagesAndSimulatesFourPlantedGenerators) {
  const fs::path dir = scratch("pipeline");
  const std::string generators = write_generators(dir);
  const Result d = run_device(dir, generators, "--envelope 2");
  ASSERT_EQ(d.exit_code, 0) << d.output;
  for (const char* f : {"device.json", "dimensions.json", "links.csv", "pivots.csv", "generator_A.dxf",
                        "generator_B.dxf", "generator_C.dxf", "generator_D.dxf"})
    EXPECT_TRUE(fs::exists(dir / "device" / f)) << f;
  const Json device = Json::parse(slurp(dir / "device" / "device.json"));
  EXPECT_EQ(device.at("generators").at("A").at("transmission").at("kind"), "bevel");
  EXPECT_EQ(device.at("generators").at("B").at("transmission").at("kind"), "direct");
  EXPECT_EQ(device.at("generators").at("C").at("transmission").at("kind"), "pulley");

  const Result s = sixbar("simulate " + shell_quoted(dir / "device" / "device.json") + " --steps 90 --turns 2 --out " +
                          shell_quoted(dir / "sim"));
  ASSERT_EQ(s.exit_code, 0) << s.output;
  std::ifstream csv(dir / "sim" / "simulation.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "theta,psi_A,psi_B,psi_C,psi_D,f_A,f_B,f_C,f_D,wrist_x,wrist_y,wrist_z,tip_x,tip_y,tip_z");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 180);
  const Json e = Json::parse(slurp(dir / "sim" / "errors.json"));
  for (const char* j : {"A", "B", "C", "D"}) {
    EXPECT_LE(e.at(j).at("rms").get<double>(), e.at(j).at("max").get<double>()) << j;
    EXPECT_GE(e.at(j).at("rms").get<double>(), 0.0) << j;
  }
  EXPECT_EQ(e.at("wrist").at("points").size(), 8u);
  EXPECT_EQ(e.at("wingtip").at("points").size(), 8u);
  EXPECT_TRUE(e.at("completed").get<bool>());
  for (const char* svg : {"wingtip_path.svg", "joint_functions.svg", "generators.svg"})
    EXPECT_TRUE(contains(slurp(dir / "sim" / svg), "</svg>")) << svg;
  // No temporary files are left behind.
  for (const auto& entry : fs::directory_iterator(dir / "sim")) EXPECT_NE(entry.path().filename().string()[0], '.');
}

// The DXF's pivot holes, read by ezdxf, sit at the dimension table's pivots.
TEST(DeviceCli, DxfHolesAreAtTheTablesPivotsThroughAnIndependentReader) {
  if (std::system("/usr/bin/python3 -c 'import ezdxf' 2>/dev/null") != 0) GTEST_SKIP() << "ezdxf not importable";
  const fs::path dir = scratch("dxf");
  const Result d = run_device(dir, write_generators(dir));
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const fs::path script = dir / "holes.py";
  std::ofstream(script) << "import sys, ezdxf\n"
                           "doc = ezdxf.readfile(sys.argv[1])\n"
                           "for c in doc.modelspace().query('CIRCLE'):\n"
                           "    print(c.dxf.layer, repr(c.dxf.center.x), repr(c.dxf.center.y), repr(c.dxf.radius))\n"
                           "print('arcs', len(doc.modelspace().query('ARC')), 'lines', len(doc.modelspace().query('LINE')))\n";
  const Json table = Json::parse(slurp(dir / "device" / "dimensions.json"));
  for (const char* joint : {"A", "B", "C", "D"}) {
    const fs::path dxf = dir / "device" / (std::string("generator_") + joint + ".dxf");
    const fs::path listing = dir / (std::string(joint) + ".txt");
    ASSERT_EQ(std::system(("/usr/bin/python3 " + shell_quoted(script) + " " + shell_quoted(dxf) + " > " + shell_quoted(listing)).c_str()), 0);
    std::ifstream in(listing);
    const Json& pivots = table.at("generators").at(joint).at("pivots");
    int holes = 0, arcs = -1, lines = -1;
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string layer;
      words >> layer;
      if (layer == "arcs") {
        std::string word;
        words >> arcs >> word >> lines;
        continue;
      }
      double x, y, r;
      words >> x >> y >> r;
      // The hole belongs to a pivot the layer's link holds (layer names end in the link's pivots).
      const std::string link = layer.substr(layer.find('_') + 1);
      double nearest = 1e300;
      for (char p : link) {
        const Json& xy = pivots.at(std::string(1, p));
        nearest = std::min(nearest, std::hypot(x - xy[0].get<double>(), y - xy[1].get<double>()));
      }
      EXPECT_LT(nearest, 1e-9) << joint << " " << line;
      ++holes;
    }
    EXPECT_EQ(holes, 2 + 2 + 3 + 3 + 2 + 2) << joint;  // AB, AC, BDF, CGH, DG, FH
    EXPECT_EQ(arcs, holes) << joint;                     // one rounded end per pivot of each plate
    EXPECT_EQ(lines, holes) << joint;
  }
}

// A random linkage whose crank does not turn fully on its working branch, as generator-file JSON.
Json locking_linkage() {
  std::mt19937_64 rng(7);
  sixbar::mechanism::Linkage l;
  while (true) {
    l = sixbar::mechanism::random_linkage(rng);
    const auto a = sixbar::mechanism::analyze_function_generator(l);
    if (a.working_branch >= 0 && !a.crank_fully_rotates) break;
  }
  return {{"C", {l.C.real(), l.C.imag()}}, {"D", {l.D.real(), l.D.imag()}}, {"F", {l.F.real(), l.F.imag()}},
          {"G", {l.G.real(), l.G.imag()}}, {"H", {l.H.real(), l.H.imag()}}};
}

TEST(DeviceCli, ALockingGeneratorIsRefusedNamingItsFileAndTheCrankAngle) {
  const fs::path dir = scratch("locking");
  const std::string generators = write_generators(dir);
  Json c = Json::parse(slurp(dir / "C.json"));
  c["linkage"] = locking_linkage();
  std::ofstream(dir / "C.json") << c.dump();
  const Result d = run_device(dir, generators);
  EXPECT_EQ(d.exit_code, 2) << d.output;
  EXPECT_TRUE(contains(d.output, "C.json: generator C locks at crank angle theta = ")) << d.output;
  EXPECT_FALSE(fs::exists(dir / "device" / "device.json"));
}

// A generator file with a refined linkage: the device builds the refined one, not the synthesized one
// (docs/generator-file.md): a refined linkage that locks stops the device, a sound one does not.
TEST(DeviceCli, TheRefinedLinkageIsTheOneBuilt) {
  const fs::path dir = scratch("refined");
  const std::string generators = write_generators(dir);
  Json c = Json::parse(slurp(dir / "C.json"));
  Json refined = {{"linkage", locking_linkage()}, {"phi_start", c["phi_start"]}, {"psi_start", c["psi_start"]},
                  {"structural_error", 0.001}, {"rms_error", 0.0005}, {"transmission", c["transmission"]},
                  {"link_length_ratio", 5.0}, {"meets", {{"phi", {0.0, 1.0}}, {"psi", {0.0, 0.1}}}}, {"iterations", 3}};
  c["refined"] = refined;
  std::ofstream(dir / "C.json") << c.dump();
  const Result locked = run_device(dir, generators);
  EXPECT_EQ(locked.exit_code, 2) << locked.output;
  EXPECT_TRUE(contains(locked.output, "C.json: generator C locks at crank angle theta = ")) << locked.output;
  refined["linkage"] = c["linkage"];  // the synthesized linkage, which turns fully, as the refined one
  c["refined"] = refined;
  std::ofstream(dir / "C.json") << c.dump();
  const Result sound = run_device(dir, generators);
  EXPECT_EQ(sound.exit_code, 0) << sound.output;
}

// A device file whose generator C locks: simulate writes the rows up to the stop and fails naming it.
TEST(DeviceCli, SimulatingALockingDeviceReportsTheGeneratorAndCrankAngle) {
  const fs::path dir = scratch("locking_simulation");
  ASSERT_EQ(run_device(dir, write_generators(dir)).exit_code, 0);
  Json device = Json::parse(slurp(dir / "device" / "device.json"));
  device["generators"]["C"]["linkage"] = locking_linkage();
  const fs::path file = dir / "locking.json";
  std::ofstream(file) << device.dump();
  const Result r = sixbar("simulate " + shell_quoted(file) + " --out " + shell_quoted(dir / "sim"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, file.string() + ": generators.C: dead point at crank angle theta = ")) << r.output;
  const Json e = Json::parse(slurp(dir / "sim" / "errors.json"));
  EXPECT_FALSE(e.at("completed").get<bool>());
  ASSERT_EQ(e.at("events").size(), 1u);
  EXPECT_EQ(e.at("events")[0].at("joint"), "C");
  EXPECT_EQ(e.at("events")[0].at("kind"), "dead point");
}

TEST(DeviceCli, BadGeneratorFilesAreRefusedNamingTheFileAndKey) {
  const fs::path dir = scratch("bad_generators");
  const std::string generators = write_generators(dir);
  const Json good = Json::parse(slurp(dir / "B.json"));
  struct Case {
    std::string edit, expected;
  };
  auto with = [&](const std::function<void(Json&)>& change) {
    Json j = good;
    change(j);
    std::ofstream(dir / "B.json") << j.dump();
  };
  with([](Json& j) { j["extra"] = 1; });
  Result r = run_device(dir, generators);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "B.json: unknown field 'extra'")) << r.output;
  with([](Json& j) { j.erase("psi_start"); });
  r = run_device(dir, generators);
  EXPECT_TRUE(contains(r.output, "B.json: missing field 'psi_start'")) << r.output;
  with([](Json& j) { j["target"]["constant"] = j["target"]["constant"].get<double>() + 0.1; });
  r = run_device(dir, generators);
  EXPECT_TRUE(contains(r.output, "B.json: target: differs from the motion's f_B")) << r.output;
  with([](Json& j) { j["phi_start"] = 1e300; });
  r = run_device(dir, generators);
  EXPECT_TRUE(contains(r.output, "B.json: generators.B.phi_start: must be a finite angle")) << r.output;
  with([](Json& j) { j["joint"] = "A"; });
  r = run_device(dir, generators);
  EXPECT_TRUE(contains(r.output, "joint: A is already driven by")) << r.output;
  std::ofstream(dir / "B.json") << R"({"format": "sixbar-generator/1", "phi_start": 1e999})";
  r = run_device(dir, generators);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "B.json")) << r.output;
}

TEST(DeviceCli, BadDeviceFilesAreRefusedBeforeSimulating) {
  const fs::path dir = scratch("bad_device");
  ASSERT_EQ(run_device(dir, write_generators(dir)).exit_code, 0);
  const Json good = Json::parse(slurp(dir / "device" / "device.json"));
  const fs::path bad = dir / "bad.json";
  auto expect_refused = [&](const std::function<void(Json&)>& change, const std::string& item) {
    Json j = good;
    change(j);
    std::ofstream(bad) << j.dump();
    const Result r = sixbar("simulate " + shell_quoted(bad) + " --out " + shell_quoted(dir / "sim"));
    EXPECT_EQ(r.exit_code, 2) << item << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, bad.string() + ": " + item)) << item << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir / "sim" / "simulation.csv")) << item;
  };
  expect_refused([](Json& j) { j["generators"].erase("C"); }, "generators: missing field 'C'");
  expect_refused([](Json& j) { j["generators"]["B"]["scale"] = 0; }, "generators.B.scale");
  expect_refused([](Json& j) { j["generators"]["A"]["scale"] = -1.5; }, "generators.A.scale");
  expect_refused([](Json& j) { j["generators"]["D"]["transmission"]["kind"] = "chain"; },
                 "generators.D.transmission.kind: unknown transmission \"chain\"");
  expect_refused([](Json& j) { j["generators"]["A"]["target"]["constant"] = 3.0; }, "generators.A.target");
  // Another motion: a longer humerus changes psi_B (psi_A = atan2(-P_z, P_x) does not depend on it).
  expect_refused([](Json& j) { j["motion"]["chain"]["l1"] = 2.5; }, "generators.B.target: differs from the motion's f_B");
  expect_refused([](Json& j) { j["generators"]["C"]["placement"]["layer"] = 0; }, "generators.C.placement.layer");
  expect_refused([](Json& j) { j["format"] = "sixbar-device/0"; }, "format");
  std::ofstream(bad) << "{ not json";
  const Result r = sixbar("simulate " + shell_quoted(bad) + " --out " + shell_quoted(dir / "sim"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, bad.string())) << r.output;
}

TEST(DeviceCli, AnUnwritableOutputFolderIsRefusedFirst) {
  const fs::path dir = scratch("unwritable");
  std::ofstream(dir / "file") << "x";
  const Result r = sixbar("simulate " + shell_quoted(dir / "missing.json") + " --out " + shell_quoted(dir / "file" / "sub"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "cannot write the output folder")) << r.output;
}

}  // namespace

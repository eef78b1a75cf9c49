// `sixbar design` run as a user would, with its generator sweeps planted: four planted generators, recorded
// in DIR/stages.json with the keys of this motion and these settings, are reused without a generic set,
// packaged, simulated and reported; a changed setting sweeps again (and needs the set).
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "cli_support.h"
#include "candidates/generator_search.h"
#include "candidates/ranking.h"
#include "io/candidates_file.h"
#include "io/functions_file.h"
#include "io/generator_file.h"
#include "io/stage_ledger.h"
#include "support/planting.h"

namespace sixbar {
namespace {

namespace fs = std::filesystem;

fs::path motion_file() { return fs::path(SIXBAR_SOURCE_DIR) / "data" / "magpie" / "motion.json"; }

// DIR/generator_J/ as the sweep writes it, for a planted linkage that turns fully, and its ledger entry.
void plant_sweeps(const fs::path& dir, const trajectory::JointFunctions& f, int joints = 4) {
  io::StageLedger ledger(dir);
  const std::string motion = io::file_fingerprint(motion_file());
  for (trajectory::Joint j : trajectory::kJoints) {
    if (static_cast<int>(j) >= joints) break;
    // Drawn until both transmission angles stay 30 degrees from a lock: packaging refuses less than 20.
    std::mt19937_64 rng(100 + static_cast<int>(j));
    std::optional<mechanism::PlantedTask> planted;
    for (int draw = 0; draw < 200 && !planted; ++draw) {
      planted = mechanism::plant_task(rng);
      if (planted && (planted->analysis.transmission.min < 0.53 || planted->analysis.transmission.max > 2.62)) planted.reset();
    }
    ASSERT_TRUE(planted.has_value());
    io::GeneratorFile g;
    g.joint = j;
    const auto& L = planted->linkage;
    g.linkage = {L.C, L.D, L.F, L.G, L.H};
    g.phi_start = 0;
    g.psi_start = f[j].value(0);
    g.target = f[j];
    g.tasks.phi.assign(planted->tasks.phi.begin(), planted->tasks.phi.end());
    g.tasks.psi.assign(planted->tasks.psi.begin(), planted->tasks.psi.end());
    g.crank_fully_rotates = true;
    g.k = 11;
    g.transmission_min = planted->analysis.transmission.min;
    g.transmission_max = planted->analysis.transmission.max;
    g.link_length_ratio = planted->analysis.link_length_ratio;
    const fs::path folder = dir / (std::string("generator_") + trajectory::joint_letter(j));
    fs::create_directories(folder);
    io::write_generator_file(folder / "generator.json", g);
    candidates::Table4 t;
    t.linkage_solutions = 2;
    t.design_candidates = 3;
    t.k_points(11) = 3;
    t.fully_rotating = 3;
    io::save_table4_file(folder / "table4.json", t);
    ledger.finish(folder.filename().string(), io::sweep_key(motion, trajectory::joint_letter(j), 2, 600, 1, 0.02,
                                                                candidates::choice_signature(candidates::SearchOptions{})));
  }
}

TEST(DesignCli, RecordedSweepsAreReusedThenPackagedSimulatedAndReported) {
  const fs::path dir = test::scratch_dir("design_cli", "reuse");
  auto run = test::run_sixbar("fit --out '" + (dir / "fit").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path out = dir / "design";
  plant_sweeps(out, io::read_functions_file(dir / "fit" / "functions.json"));
  const std::string no_cache = "SIXBAR_CACHE_DIR='" + (dir / "no-cache").string() + "' ";
  run = test::run_sixbar("design --out '" + out.string() + "' --no-progress", no_cache);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* letter : {"A", "B", "C", "D"})
    EXPECT_NE(run.output.find(std::string("generator_") + letter + ": reused"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "no-cache")) << "a reused sweep needs no generic set";
  for (const char* file : {"report.html", "device/device.json", "device/generator_A.dxf", "simulation/simulation.csv",
                           "simulation/errors.json", "fit/functions.json"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream csv(out / "simulation" / "simulation.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "theta,psi_A,psi_B,psi_C,psi_D,f_A,f_B,f_C,f_D,wrist_x,wrist_y,wrist_z,tip_x,tip_y,tip_z");
  std::ifstream html(out / "report.html");
  std::stringstream text;
  text << html.rdbuf();
  const std::string page = text.str();
  EXPECT_NE(page.find("Table 4"), std::string::npos);
  for (const char* external : {"src=\"http", "href=\"http", "<link", "@import"})  // offline: nothing fetched
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  EXPECT_NE(page.find("generated wingtip"), std::string::npos);  // Fig. 9 from the simulation
  // The motion is named by its file and fingerprint, never by a path of the machine that made the page.
  EXPECT_NE(page.find("motion: the built-in magpie (data/magpie/motion.json, fingerprint "), std::string::npos);
  EXPECT_EQ(page.find(SIXBAR_SOURCE_DIR), std::string::npos);
  EXPECT_EQ(page.find(fs::absolute(dir).string()), std::string::npos);
}

TEST(DesignCli, AChangedSettingSweepsAgainInsteadOfReusing) {
  const fs::path dir = test::scratch_dir("design_cli", "changed");
  auto run = test::run_sixbar("fit --out '" + (dir / "fit").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path out = dir / "design";
  plant_sweeps(out, io::read_functions_file(dir / "fit" / "functions.json"));
  // A cache folder under a regular file: the set cannot be computed there, so the sweep stops at once.
  std::ofstream(dir / "blocker") << "x";
  run = test::run_sixbar("design --out '" + out.string() + "' --no-progress --seed 2",
                         "SIXBAR_CACHE_DIR='" + (dir / "blocker" / "cache").string() + "' ");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(run.output.find("generator_A: reused"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("blocker"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out / "report.html"));
}

std::string contents(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DesignCli, ARunStoppedInTheSweepsKeepsTheJointsItFinishedAndEndsAsAnUninterruptedRun) {
  const fs::path dir = test::scratch_dir("design_cli", "resume");
  auto run = test::run_sixbar("fit --out '" + (dir / "fit").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto f = io::read_functions_file(dir / "fit" / "functions.json");
  // Stopped after the sweeps of A and B: C's sweep needs the generic set, which cannot be made here.
  const fs::path stopped = dir / "stopped";
  plant_sweeps(stopped, f, 2);
  std::ofstream(dir / "blocker") << "x";
  run = test::run_sixbar("design --out '" + stopped.string() + "' --no-progress",
                         "SIXBAR_CACHE_DIR='" + (dir / "blocker" / "cache").string() + "' ");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("generator_B: reused"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("generator_C: reused"), std::string::npos) << run.output;
  // The sweeps of C and D finish (planted here); the run goes on and ends as one that was never stopped.
  plant_sweeps(stopped, f, 4);
  const fs::path whole = dir / "whole";
  plant_sweeps(whole, f, 4);
  const std::string no_cache = "SIXBAR_CACHE_DIR='" + (dir / "no-cache").string() + "' ";
  run = test::run_sixbar("design --out '" + stopped.string() + "' --no-progress", no_cache);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  run = test::run_sixbar("design --out '" + whole.string() + "' --no-progress", no_cache);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file : {"device/device.json", "simulation/simulation.csv", "simulation/errors.json"})
    EXPECT_EQ(contents(stopped / file), contents(whole / file)) << file;
}

TEST(DesignCli, BadFlagsStopBeforeAnyWork) {
  const fs::path dir = test::scratch_dir("design_cli", "flags");
  for (const std::string flags : {"--sets 0", "--budget 0s", "--tolerance 4", "--steps 3"}) {
    const auto run = test::run_sixbar("design --out '" + (dir / "out").string() + "' " + flags);
    EXPECT_EQ(run.exit_code, 2) << flags << ": " << run.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << flags;
  }
}

}  // namespace
}  // namespace sixbar

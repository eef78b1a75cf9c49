// `sixbar tasks` and `sixbar candidates` run as a user would: a planted design problem (a linkage, its
// own task positions and a Fourier fit of its own function as the target) and a synthesis folder holding
// the planted linkage among linkages of other tasks.
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "../candidates/candidates_test_support.h"
#include "cli_support.h"
#include "io/json_file.h"
#include "io/linkages_csv.h"
#include "io/task_spec_file.h"
#include "support/planting.h"
#include "mechanism/symmetry.h"

namespace sixbar {
namespace {

namespace fs = std::filesystem;

io::LinkageJoints joints(const mechanism::Linkage& L) { return {L.C, L.D, L.F, L.G, L.H}; }

struct Fixture {
  fs::path dir, tasks, synthesis;
  candidates::testing::PlantedDesign design;
};

Fixture planted_folder(const std::string& name) {
  Fixture f;
  f.dir = test::scratch_dir("candidates_cli", name);
  f.design = candidates::testing::planted_design(2026);
  f.tasks = f.dir / "tasks.json";
  io::save_task_spec_file(f.tasks, f.design.spec);
  f.synthesis = f.dir / "synthesis";
  fs::create_directories(f.synthesis);
  std::vector<io::LinkageJoints> rows = {joints(f.design.linkage),
                                         joints(mechanism::linkage_from_unknowns(mechanism::sigma(f.design.linkage.unknowns())))};
  io::write_linkages_csv(f.synthesis / "linkages.csv", rows);
  return f;
}

std::vector<std::string> lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CandidatesCli, APlantedLinkageIsRankedFirstWithTable4) {
  const Fixture f = planted_folder("planted");
  const fs::path out = f.dir / "out";
  const auto run = test::run_sixbar("candidates '" + f.tasks.string() + "' --synthesis '" + f.synthesis.string() +
                                    "' --out '" + out.string() + "' --no-progress --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto rows = lines(out / "candidates.csv");
  ASSERT_EQ(rows.size(), 4u);  // the header and the cognate triple
  EXPECT_EQ(rows[0].rfind("re_C,im_C,re_D,im_D,re_F,im_F,re_G,im_G,re_H,im_H,rank,", 0), 0u);
  for (const char* column : {",k,", ",crank_fully_rotates,", ",structural_error,", ",transmission_min,",
                             ",transmission_max,", ",source,"})
    EXPECT_NE(rows[0].find(column), std::string::npos) << column;
  const io::Json table = io::load_json_file(out / "table4.json");
  EXPECT_EQ(table["linkage_solutions"], 2);
  EXPECT_EQ(table["design_candidates"], 3);
  EXPECT_EQ(table["points"]["11"], 3);
  EXPECT_EQ(table["fully_rotating"], 3);
  EXPECT_TRUE(fs::exists(out / "best_1_linkage.svg"));
  EXPECT_TRUE(fs::exists(out / "best_1_psi.svg"));
}

TEST(CandidatesCli, BadInputStopsBeforeAnyWorkAndWritesNothing) {
  const Fixture f = planted_folder("bad");
  // A tasks file without its target.
  io::Json plain = io::load_json_file(f.tasks);
  plain.erase("target");
  const fs::path untargeted = f.dir / "plain.json";
  io::save_json_file(untargeted, plain);
  const fs::path out = f.dir / "out";
  auto run = test::run_sixbar("candidates '" + untargeted.string() + "' --synthesis '" + f.synthesis.string() +
                              "' --out '" + out.string() + "' --no-progress");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("plain.json: no 'target'"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
  // A synthesis folder made for other task positions.
  const auto other = candidates::testing::planted_design(77);
  const fs::path other_tasks = f.dir / "other.json";
  io::save_task_spec_file(other_tasks, other.spec);
  run = test::run_sixbar("candidates '" + other_tasks.string() + "' --synthesis '" + f.synthesis.string() +
                         "' --out '" + out.string() + "' --no-progress");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("other task positions"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(TasksCli, WritesElevenPositionsOnTheFittedFunctionAndRefusesAnUnknownJoint) {
  const fs::path dir = test::scratch_dir("candidates_cli", "tasks");
  auto run = test::run_sixbar("fit --out '" + (dir / "fit").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path tasks = dir / "tasks.json";
  run = test::run_sixbar("tasks '" + (dir / "fit" / "functions.json").string() + "' --joint B --start 0.7 --spacing arclength --out '" +
                         tasks.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto spec = io::load_task_spec_file(tasks);  // validates psi_start against the target
  EXPECT_EQ(spec.joint, trajectory::Joint::B);
  EXPECT_DOUBLE_EQ(spec.phi_start, 0.7);
  EXPECT_LT(candidates::task_target_mismatch(spec), 1e-12);
  // The file is a tasks file for analyze (and synthesize) too.
  run = test::run_sixbar("analyze '" + std::string(SIXBAR_SOURCE_DIR) + "/examples/linkage.json' --tasks '" +
                         tasks.string() + "' --out '" + (dir / "analyze").string() + "'");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  run = test::run_sixbar("tasks '" + (dir / "fit" / "functions.json").string() + "' --joint Z --out '" +
                         (dir / "z.json").string() + "'");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--joint"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "z.json"));
}

// `sixbar generator` refuses bad flags and inputs before any synthesis, naming the flag or file, and
// writes nothing (its sweep itself is tested with planted answers in tests/candidates).
TEST(GeneratorCli, BadInputStopsBeforeAnyWorkAndWritesNothing) {
  const fs::path dir = test::scratch_dir("candidates_cli", "generator_bad");
  auto run = test::run_sixbar("fit --out '" + (dir / "fit").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string functions = test::shell_quoted(dir / "fit" / "functions.json");
  const fs::path out = dir / "generator";
  const struct {
    std::string flags, named;
  } cases[] = {
      {functions + " --joint E", "--joint"},
      {functions + " --joint A --budget 0s", "--budget"},
      {functions + " --joint A --tolerance 4", "--tolerance"},
      {functions + " --joint A --refine -1", "--refine"},
      {functions + " --joint A --refine 2000", "--refine"},
      {functions + " --joint A --sets 0", "--sets"},
      {test::shell_quoted(dir / "none.json") + " --joint A", "none.json"},
      {functions + " --joint A --generic " + test::shell_quoted(dir / "no-set.sxs"), "no-set.sxs"},
  };
  for (const auto& c : cases) {
    run = test::run_sixbar("generator " + c.flags + " --out " + test::shell_quoted(out));
    EXPECT_EQ(run.exit_code, 2) << c.flags << "\n" << run.output;
    EXPECT_NE(run.output.find(c.named), std::string::npos) << c.flags << "\n" << run.output;
    EXPECT_FALSE(fs::exists(out / "generator.json")) << c.flags;
  }
}

}  // namespace
}  // namespace sixbar

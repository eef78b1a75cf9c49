// `sixbar generic`, `export` and `synthesize` run as a user would, including a run killed with -9 and
// resumed from its checkpoint (issue 5, item 3).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "cli_support.h"
#include "homotopy/set_file.h"
#include "homotopy/solution_store.h"
#include "synthesis/generic_set.h"

extern char** environ;

namespace sixbar {
namespace {

namespace fs = std::filesystem;
using test::run_sixbar;

std::size_t checkpoint_orbits(const fs::path& checkpoint, std::vector<homotopy::Complex>* reps) {
  homotopy::SetFile file = homotopy::read_set_file(checkpoint);
  const auto& sols = file.complex_blocks.at("node0.solutions");
  if (reps) *reps = sols;
  return sols.size() / 10;
}

TEST(GenericCli, KilledRunResumesWithoutLosingOrbits) {
  fs::path dir = test::scratch_dir("generic_cli_test", "kill");
  fs::path out = dir / "set.sxs", checkpoint = dir / "set.sxs.checkpoint";
  std::string binary = test::sixbar_binary();
  std::vector<std::string> args = {binary, "generic", "--out", out.string(), "--threads", "2", "--seed", "5",
                                   "--checkpoint-every", "0.3", "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  ASSERT_EQ(posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  // Wait for a checkpoint with some orbits in it, however long the machine takes (ctest's timeout bounds
  // it), then kill the run without warning. A run that ends by itself first is a failure, not a wait.
  std::size_t before = 0;
  int status = 0;
  bool exited = false;
  while (before < 8 && !exited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    exited = waitpid(pid, &status, WNOHANG) == pid;
    if (fs::exists(checkpoint)) before = checkpoint_orbits(checkpoint, nullptr);
  }
  ASSERT_FALSE(exited) << "the run ended before its checkpoint held 8 orbits";
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::vector<homotopy::Complex> saved;
  std::size_t at_kill = checkpoint_orbits(checkpoint, &saved);  // still readable after the kill
  EXPECT_FALSE(fs::exists(out));

  auto resumed = run_sixbar("generic --resume --out '" + out.string() + "' --threads 2 --quiet --target-orbits " +
                            std::to_string(at_kill + 10));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("status: target_reached"), std::string::npos) << resumed.output;
  synthesis::GenericSet set = synthesis::load_generic_set(out);
  EXPECT_GE(set.orbits(), at_kill + 10);
  homotopy::SolutionStore final_set(10, 1e-9);
  for (std::size_t i = 0; i < set.orbits(); ++i) final_set.insert(&set.representatives[10 * i]);
  for (std::size_t i = 0; i < at_kill; ++i)
    EXPECT_NE(final_set.find(&saved[10 * i]), homotopy::SolutionStore::npos) << "orbit " << i << " was lost";

  auto exported = run_sixbar("export '" + out.string() + "' --csv '" + (dir / "csv").string() + "'");
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  std::ifstream csv(dir / "csv" / "solutions.csv");
  std::string line;
  std::size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 1 + 6 * set.orbits());
}

// `generic --task-space` without a complete set: monodromy within the task space, into the cache, with
// checkpoints that a stopped run resumes from; at the base point a derivation with the same seed uses.
TEST(GenericCli, TaskSpaceSetIsComputedWithoutTheCompleteSet) {
  fs::path dir = test::scratch_dir("generic_cli_test", "task_space_direct");
  const std::string cache = "SIXBAR_CACHE_DIR='" + dir.string() + "' ";
  auto r = run_sixbar("generic --task-space --threads 2 --quiet --target-orbits 20", cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path direct = dir / "stephenson2-task-space.sxs";
  ASSERT_TRUE(fs::exists(direct)) << r.output;
  EXPECT_FALSE(fs::exists(dir / "stephenson2-generic.sxs")) << "no complete set is computed";
  const synthesis::GenericSet set = synthesis::load_generic_set(direct);
  EXPECT_TRUE(set.task_space);
  EXPECT_EQ(set.status, "target_reached");
  EXPECT_GE(set.orbits(), 20u);
  EXPECT_NE(r.output.find("orbits: " + std::to_string(set.orbits())), std::string::npos) << r.output;
  // Stopped by its budget, a run leaves its checkpoint, and --resume goes on from it.
  const fs::path stopped = dir / "stopped.sxs";
  r = run_sixbar("generic --task-space --threads 2 --quiet --budget 2s --out '" + stopped.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(stopped.string() + ".checkpoint")) << r.output;
  const synthesis::GenericSet first = synthesis::load_generic_set(stopped);
  EXPECT_NE(r.output.find("continue with `sixbar generic --task-space --resume --out " + stopped.string()),
            std::string::npos)
      << r.output;
  r = run_sixbar("generic --task-space --threads 2 --quiet --resume --target-orbits " +
                 std::to_string(first.orbits() + 50) + " --out '" + stopped.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const synthesis::GenericSet resumed = synthesis::load_generic_set(stopped);
  EXPECT_EQ(resumed.parameters, first.parameters);
  EXPECT_GT(resumed.orbits(), first.orbits());
  EXPECT_GT(resumed.statistics["paths_tracked"].get<std::size_t>(), first.statistics["paths_tracked"].get<std::size_t>());
  // The same base point as a derivation with the same seed (here from a small complete set).
  r = run_sixbar("generic --threads 2 --seed 3 --quiet --target-orbits 4", cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path derived = dir / "derived.sxs";
  r = run_sixbar("generic --task-space --derive --threads 2 --quiet --out '" + derived.string() + "'", cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(synthesis::load_generic_set(derived).parameters, set.parameters);
  r = run_sixbar("generic --derive --quiet --out '" + (dir / "x.sxs").string() + "'", cache);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--derive: only with --task-space"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// `generic --task-space --derive` derives the task-space set from a (small) complete set, and `synthesize`
// finds it in the cache before the complete set and says which it used.
TEST(GenericCli, TaskSpaceSetIsDerivedCachedAndUsed) {
  fs::path dir = test::scratch_dir("generic_cli_test", "task_space");
  const std::string cache = "SIXBAR_CACHE_DIR='" + dir.string() + "' ";
  auto r = run_sixbar("generic --task-space --derive --quiet", cache);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no complete generic set"), std::string::npos) << r.output;
  r = run_sixbar("generic --threads 2 --seed 3 --quiet --target-orbits 12", cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_sixbar("generic --task-space --derive --threads 2 --quiet", cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path derived = dir / "stephenson2-task-space.sxs";
  ASSERT_TRUE(fs::exists(derived)) << r.output;
  const synthesis::GenericSet set = synthesis::load_generic_set(derived);
  EXPECT_TRUE(set.task_space);
  EXPECT_NE(r.output.find("orbits: " + std::to_string(set.orbits())), std::string::npos) << r.output;
  r = run_sixbar("generic --task-space --quiet --from '" + derived.string() + "' --out '" + (dir / "again.sxs").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("task-space set already"), std::string::npos) << r.output;
  // --close on the task-space set: monodromy within the task space, here stopped by its budget.
  const fs::path closed = dir / "closed.sxs", closing = dir / "closing.checkpoint";
  r = run_sixbar("generic --task-space --close --budget 1s --threads 2 --quiet --from '" + derived.string() +
                 "' --out '" + closed.string() + "' --checkpoint '" + closing.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("closed: " + std::to_string(set.orbits()) + " orbits before"), std::string::npos) << r.output;
  const synthesis::GenericSet stopped = synthesis::load_generic_set(closed);
  EXPECT_GE(stopped.orbits(), set.orbits());
  // The closing keeps checkpoints, and --resume continues from them with the set at --out as its input:
  // the path count goes on from the interrupted run's. (From 12 orbits of the complete set the closing
  // grows towards the whole task-space set, so it does not saturate here.)
  EXPECT_TRUE(fs::exists(closing)) << r.output;
  if (stopped.status == "budget_exhausted") {  // the hint names the custom checkpoint too
    EXPECT_NE(r.output.find("--task-space --close --resume --out " + closed.string() + " --checkpoint " + closing.string()),
              std::string::npos)
        << r.output;
  }
  r = run_sixbar("generic --task-space --derive --resume --quiet --out '" + closed.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("only closing"), std::string::npos) << r.output;
  r = run_sixbar("generic --task-space --close --resume --budget 3s --threads 2 --quiet --out '" + closed.string() +
                 "' --checkpoint '" + closing.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Resumed from the partial set at --out, the closing still reports the count it began with.
  EXPECT_NE(r.output.find("closed: " + std::to_string(set.orbits()) + " orbits before"), std::string::npos) << r.output;
  const synthesis::GenericSet resumed = synthesis::load_generic_set(closed);
  EXPECT_TRUE(resumed.task_space);
  EXPECT_EQ(resumed.parameters, set.parameters);
  EXPECT_GE(resumed.orbits(), stopped.orbits());
  EXPECT_GT(resumed.statistics["closed"]["paths_tracked"].get<std::size_t>(),
            stopped.statistics["closed"]["paths_tracked"].get<std::size_t>());
  // A checkpoint is refused for a set at other parameters (another seed's derivation).
  const fs::path other = dir / "other.sxs";
  r = run_sixbar("generic --task-space --derive --seed 9 --threads 2 --quiet --out '" + other.string() + "'", cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  fs::copy_file(closing, other.string() + ".checkpoint");
  r = run_sixbar("generic --task-space --close --resume --quiet --out '" + other.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("other base parameters"), std::string::npos) << r.output;
  r = run_sixbar("generic --task-space --close --resume --quiet --out '" + (dir / "nothing.sxs").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no task-space set"), std::string::npos) << r.output;

  r = run_sixbar("synthesize '" + std::string(SIXBAR_SOURCE_DIR) + "/examples/tasks.json' --threads 2 --no-progress --out '" +
                     (dir / "out").string() + "'",
                 cache);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream summary(dir / "out" / "summary.json");
  std::stringstream buffer;
  buffer << summary.rdbuf();
  const std::string text = buffer.str();
  EXPECT_NE(text.find("task_space"), std::string::npos) << text;
  EXPECT_NE(text.find("\"paths\": " + std::to_string(set.orbits())), std::string::npos) << text;
  // A set this small gives the route pilot no sample: the default seed's gamma, reported for a rerun.
  EXPECT_NE(text.find("\"route_seed\": 1,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"pilot_paths\": 0,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"cognate_rescued\": "), std::string::npos) << text;
  EXPECT_NE(r.output.find("route: seed 1 (no route pilot: " + std::to_string(set.orbits()) + " paths are too few"),
            std::string::npos)
      << r.output;
  r = run_sixbar("synthesize '" + std::string(SIXBAR_SOURCE_DIR) + "/examples/tasks.json' --route-candidates 0", cache);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--route-candidates: Value 0 not in range 1 to 64"), std::string::npos) << r.output;
}

TEST(GenericCli, BadInputIsRefusedClearly) {
  fs::path dir = test::scratch_dir("generic_cli_test", "bad");
  auto r = run_sixbar("generic --out '" + (dir / "x.sxs").string() + "' --budget soon");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--budget"), std::string::npos) << r.output;
  r = run_sixbar("generic --resume --out '" + (dir / "none.sxs").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no checkpoint"), std::string::npos) << r.output;
  { std::ofstream(dir / "junk.sxs") << "junk junk junk junk junk junk junk"; }
  r = run_sixbar("export '" + (dir / "junk.sxs").string() + "' --csv '" + (dir / "csv").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a sixbar solution-set file"), std::string::npos) << r.output;
  { std::ofstream(dir / "tasks.json") << R"({"phi": [0, 1], "psi": [0, 1]})"; }
  r = run_sixbar("synthesize '" + (dir / "tasks.json").string() + "' --generic '" + (dir / "none.sxs").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("11"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sixbar

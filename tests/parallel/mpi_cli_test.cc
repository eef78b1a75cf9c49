// `mpirun -np 2 sixbar synthesize` as a user would run it: rank 1 tracks paths, rank 0 writes the same
// files as the threaded run (linkages.csv byte for byte, the same counts in summary.json).
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../app/cli_support.h"
#include "synthesis/generic_set.h"
#include "synthesis/task_space_set.h"

namespace sixbar {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

synthesis::GenericSet small_set(std::size_t orbits) {
  synthesis::GenericSetOptions options;
  options.threads = 2;
  options.seed = 7;
  options.target_orbits = orbits;
  return synthesis::compute_generic_set(options);
}

// Synthesis from the set at `set_path` under `mpirun -np 2` and threaded: the same counts and linkages.
void expect_mpi_matches_threaded(const fs::path& dir, const fs::path& set_path) {
  const std::string common = std::string(SIXBAR_SOURCE_DIR) + "/examples/tasks.json --generic " +
                             set_path.string() + " --no-progress --out ";

  const test::CommandRun threaded = test::run_sixbar("synthesize " + common + (dir / "threaded").string() + " --threads 2");
  ASSERT_EQ(threaded.exit_code, 0) << threaded.output;
  std::string command = SIXBAR_MPIEXEC;
  command += " -np 2 '";
  command += test::sixbar_binary();
  command += "' synthesize " + common + (dir / "mpi").string() + " --threads 1 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t got; (got = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, got);
  ASSERT_EQ(pclose(pipe), 0) << output;

  // Only rank 0 prints: one report line, not one per rank.
  std::size_t reports = 0;
  for (std::size_t at = output.find("written:"); at != std::string::npos; at = output.find("written:", at + 1)) ++reports;
  EXPECT_EQ(reports, 1u) << output;
  const auto a = nlohmann::json::parse(read_file(dir / "threaded" / "summary.json"));
  const auto b = nlohmann::json::parse(read_file(dir / "mpi" / "summary.json"));
  EXPECT_EQ(a["mpi_ranks"], 1);
  EXPECT_EQ(b["mpi_ranks"], 2);
  EXPECT_EQ(a["tracked_on_other_ranks"], 0);
  // Not a race: track_paths claims each remote slot's first batch before any local thread starts
  // (homotopy/solve.cc), so rank 1 tracks paths however fast rank 0's thread is.
  EXPECT_GT(b["tracked_on_other_ranks"].get<int>(), 0);
  for (const char* key : {"paths", "finite_nonsingular", "physical", "at_infinity", "singular", "failed", "double_double"})
    EXPECT_EQ(b[key], a[key]) << key;
  EXPECT_EQ(read_file(dir / "mpi" / "linkages.csv"), read_file(dir / "threaded" / "linkages.csv"));
}

TEST(MpiCli, SynthesizeUnderMpirunWritesTheThreadedResults) {
  const fs::path dir = test::scratch_dir("parallel_cli_test", "synthesize");
  synthesis::save_generic_set(dir / "set.sxs", small_set(12));
  expect_mpi_matches_threaded(dir, dir / "set.sxs");
  fs::remove_all(dir.parent_path());
}

// From a task-space set the ranks serve mechanism::TaskSpaceSystem, and the results are the same. 60
// orbits derive to about 25: with the 5 that 12 give, rank 0 sometimes tracked every path itself before
// rank 1 was asked for any.
TEST(MpiCli, SynthesizeFromATaskSpaceSetUnderMpirunWritesTheThreadedResults) {
  const fs::path dir = test::scratch_dir("parallel_cli_test", "task_space");
  synthesis::TaskSpaceSetOptions derive;
  derive.threads = 2;
  synthesis::save_generic_set(dir / "set.sxs", synthesis::derive_task_space_set(small_set(60), derive));
  expect_mpi_matches_threaded(dir, dir / "set.sxs");
  const auto summary = nlohmann::json::parse(read_file(dir / "mpi" / "summary.json"));
  EXPECT_EQ(summary["generic_set"]["parameter_space"], "task_space");
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace sixbar

// Hostile input and interrupted runs (issue 26), run as a careless user would: one error convention
// (exit 2 and "sixbar: error: FILE: item: what" for bad input and flags), outputs checked before the work
// and published whole, no set or checkpoint replaced by a less complete one, corrupt and nonsensical
// input refused by name. Generic sets here are a few orbits (well under a second each).
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "cli_support.h"
#include "homotopy/set_file.h"
#include "synthesis/generic_set.h"

namespace sixbar {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::run_sixbar;

using test::shell_quoted;

fs::path scratch(const std::string& name) { return test::scratch_dir("hostile_cli_test", name); }

fs::path write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Every entry of a folder, hidden staging folders included.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Bad input: exit 2, the prefix, and the message part; never CLI11's own codes or an internal error.
void expect_bad_input(const CommandRun& run, const std::string& part) {
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(contains(run.output, "sixbar: error: ")) << run.output;
  EXPECT_TRUE(contains(run.output, part)) << "expected '" << part << "' in: " << run.output;
  EXPECT_FALSE(contains(run.output, "internal error")) << run.output;
}

const std::string kLinkage = shell_quoted(fs::path(SIXBAR_SOURCE_DIR) / "examples" / "linkage.json");
const std::string kTasks = shell_quoted(fs::path(SIXBAR_SOURCE_DIR) / "examples" / "tasks.json");

const std::string kSquare = "INPUT\nvariable_group x, y;\nfunction f1, f2;\nf1 = x^2 - 4;\nf2 = y - x;\nEND;\n";

std::string deep_system(int depth) {
  return "INPUT\nvariable_group x;\nfunction f1;\nf1 = " + std::string(static_cast<std::size_t>(depth), '(') + "x" +
         std::string(static_cast<std::size_t>(depth), ')') + " - 1;\nEND;\n";
}

TEST(HostileCli, FlagErrorsFollowTheConvention) {
  const fs::path dir = scratch("flags");
  const fs::path system = write_file(dir / "square.input", kSquare);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::string cores = std::to_string(hw);
  const std::string ceiling = std::to_string(std::max(16u, 4 * hw));  // app/flag_checks.h, max_threads()
  const CommandRun unknown = run_sixbar("frobnicate");
  expect_bad_input(unknown, "frobnicate: unknown command (the commands: ");
  EXPECT_TRUE(contains(unknown.output, "fit, ") && contains(unknown.output, "solve-system")) << unknown.output;
  expect_bad_input(run_sixbar("fit --bogus"), "--bogus");
  expect_bad_input(run_sixbar("solve-system"), "FILE is required");
  expect_bad_input(run_sixbar("fit --motion ''"), "--motion: an empty value");
  expect_bad_input(run_sixbar("analyze " + kLinkage + " --phi ''"), "--phi");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(system) + " --seed -5"), "--seed: '-5' is not an integer");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(system) + " --seed 99999999999999999999"),
                   "--seed: '99999999999999999999' is not an integer");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(system) + " --threads 100000"),
                   "--threads: 100000 threads is more than " + ceiling + ", the most allowed on the " + cores + " cores");
  expect_bad_input(run_sixbar("generic --threads 100000 --out " + shell_quoted(dir / "x.sxs")), "--threads: 100000");
  expect_bad_input(run_sixbar("synthesize " + kTasks + " --threads 100000"), "--threads: 100000");
  expect_bad_input(run_sixbar("generic --out " + shell_quoted(dir / "x.sxs") + " --budget 5m-4m"), "--budget: '5m-4m'");
  expect_bad_input(run_sixbar("generic --out " + shell_quoted(dir / "x.sxs") + " --budget 1e-300s"), "--budget: '1e-300s'");
  expect_bad_input(run_sixbar("generic --out " + shell_quoted(dir / "x.sxs") + " --budget 0.5s"), "shorter than");
  expect_bad_input(run_sixbar("generic --target-orbits -1 --out " + shell_quoted(dir / "x.sxs")), "--target-orbits");
  // A range error is short: no DBL_MAX printed in full.
  const CommandRun range = run_sixbar("verify --residual-tolerance -1");
  expect_bad_input(range, "--residual-tolerance: '-1' is not positive");
  EXPECT_LT(range.output.size(), 200u) << range.output;
  EXPECT_FALSE(fs::exists(dir / "x.sxs"));
  // --help and --version still succeed.
  EXPECT_EQ(run_sixbar("--help").exit_code, 0);
  EXPECT_EQ(run_sixbar("--version").exit_code, 0);
}

TEST(HostileCli, BertiniParserBoundsNestingAndRefusesOverflow) {
  const fs::path dir = scratch("bertini");
  auto solve = [&](const std::string& name, const std::string& text) {
    return run_sixbar("solve-system " + shell_quoted(write_file(dir / (name + ".input"), text)) + " --out " +
                      shell_quoted(dir / name));
  };
  // The issue's reproductions: 20,000 parentheses, 50,000 chained '^', 200,000 unary minuses (SIGSEGV before).
  expect_bad_input(solve("parens", deep_system(20000)), "parens.input: line 4, column ");
  expect_bad_input(solve("parens", deep_system(20000)), "nests deeper than 500 levels");
  std::string powers = "INPUT\nvariable_group x;\nfunction f1;\nf1 = x";
  for (int i = 0; i < 50000; ++i) powers += "^1";
  expect_bad_input(solve("powers", powers + " - 1;\nEND;\n"), "nests deeper");
  expect_bad_input(solve("minus", "INPUT\nvariable_group x;\nfunction f1;\nf1 = " + std::string(200000, '-') +
                                      "x - 1;\nEND;\n"),
                   "nests deeper");
  // Nesting within the bound still solves: (((x))) - 1 = 0 has the one root x = 1.
  const CommandRun ok = solve("nested", deep_system(400));
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(contains(read_file(dir / "nested" / "summary.json"), "\"nonsingular_finite\": 1"));
  // Overflow is refused with the place, not tracked into "max residual 0".
  expect_bad_input(solve("overflow", "INPUT\nvariable_group x;\nfunction f1;\nf1 = 1e200^2*x - 1;\nEND;\n"),
                   "overflow.input: line 4, column 11: the number computed at this '^' overflows a double");
  expect_bad_input(solve("expanded", "INPUT\nvariable_group x;\nfunction f1;\nf1 = (1e200*x)^2 - 1;\nEND;\n"),
                   "expanded.input: f1: a coefficient of its expanded form overflows");
  // Named messages: a too large exponent is not "non-integer"; the equation is f1, not "equation 0".
  expect_bad_input(solve("exponent", "INPUT\nvariable_group x;\nfunction f1;\nf1 = x^100000 - 1;\nEND;\n"),
                   "an exponent may be at most 10000 in magnitude; found 100000");
  expect_bad_input(solve("constant", "INPUT\nvariable_group x, y;\nfunction f1, f2;\nf1 = 0*x + 1;\nf2 = y;\nEND;\n"),
                   "constant.input: f1: is a constant (degree 0)");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(dir)), dir.string() + ": is a folder, not a file");
  // Sizes solve-system is not for are refused before the system is compiled (docs/solve-system.md).
  std::string big = "INPUT\nvariable_group x0";
  for (int i = 1; i < 101; ++i) big += ", x" + std::to_string(i);
  big += ";\nfunction f0";
  for (int i = 1; i < 101; ++i) big += ", f" + std::to_string(i);
  big += ";\n";
  for (int i = 0; i < 101; ++i) {  // by appends: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary
    big += "f";
    big += std::to_string(i);
    big += " = x";
    big += std::to_string(i);
    big += " - 1;\n";
  }
  expect_bad_input(solve("big", big + "END;\n"), "big.input: variable_group: 101 variables, more than the 100");
  // The count line of a parameter file is checked, not ignored.
  const fs::path with_parameter =
      write_file(dir / "p.input", "INPUT\nvariable_group x;\nparameter p;\nfunction f1;\nf1 = x^2 - p;\nEND;\n");
  const fs::path counted = write_file(dir / "p.txt", "3\n\n2 0\n");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(with_parameter) + " --parameters " + shell_quoted(counted) + " --out " +
                              shell_quoted(dir / "p")),
                   "p.txt: line 1: the count line says 3 parameters, the system has 1");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(with_parameter) + " --parameters " + shell_quoted(dir) + " --out " +
                              shell_quoted(dir / "p")),
                   "is a folder, not a file");
}

TEST(HostileCli, SolveSystemOutputsHoldOneRunOrNone) {
  const fs::path dir = scratch("atomic");
  const fs::path out = dir / "D";
  const fs::path good = write_file(dir / "ok.input", kSquare);
  ASSERT_EQ(run_sixbar("solve-system " + shell_quoted(good) + " --out " + shell_quoted(out)).exit_code, 0);
  const std::vector<std::string> files = entries(out);
  EXPECT_EQ(files, (std::vector<std::string>{"finite_solutions", "nonsingular_solutions", "real_solutions",
                                             "singular_solutions", "solutions.csv", "summary.json"}));
  const std::string summary = read_file(out / "summary.json"), finite = read_file(out / "finite_solutions");
  // The issue's reproduction: a bad system into the same folder left stub solution files there.
  const fs::path bad = write_file(dir / "bad.input", "INPUT\nvariable_group x;\nfunction f1;\nf1 = x + ;\nEND;\n");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(bad) + " --out " + shell_quoted(out)), "bad.input: line 4");
  EXPECT_EQ(entries(out), files);
  EXPECT_EQ(read_file(out / "summary.json"), summary);
  EXPECT_EQ(read_file(out / "finite_solutions"), finite);
  // Refused after the folder is opened (an unsupported start system): still nothing changes.
  const fs::path odd = write_file(dir / "odd.input", "INPUT\nvariable_group x;\nfunction f1;\nf1 = 1/x - 2;\nEND;\n");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(odd) + " --out " + shell_quoted(out)), "no total-degree start");
  EXPECT_EQ(entries(out), files);
  // An output under a file is refused before any tracking.
  write_file(dir / "plain", "x");
  expect_bad_input(run_sixbar("solve-system " + shell_quoted(good) + " --out " + shell_quoted(dir / "plain" / "D")),
                   "plain/D: cannot write the output folder");
  // summary.json records the threads that ran: at most one per path (2 paths here).
  const nlohmann::json s = nlohmann::json::parse(summary);
  EXPECT_LE(s["threads"].get<int>(), 2);
  EXPECT_GE(s["threads"].get<int>(), 1);
}

// Under a tight memory limit a thread or an allocation fails: an internal error (exit 1) that says so,
// never std::terminate's abort, and the output folder holds no partial file.
TEST(HostileCli, AMachineThatRefusesThreadsOrMemoryGivesAnErrorNotAnAbort) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limits allow";
#endif
  const fs::path dir = scratch("ulimit");
  const fs::path system = fs::path(SIXBAR_SOURCE_DIR) / "examples" / "systems" / "katsura-5.input";
  int refused = 0;
  for (int kb : {12000, 16000, 20000, 25000, 30000, 40000}) {
    const fs::path out = dir / std::to_string(kb);
    const CommandRun run = run_sixbar("solve-system " + shell_quoted(system) + " --out " + shell_quoted(out) +
                                          " --threads 16",  // more than cores is allowed up to max_threads()
                                      "ulimit -v " + std::to_string(kb) + "; ");
    if (contains(run.output, "error while loading shared libraries")) continue;  // sixbar never started
    EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 1) << kb << " KB: " << run.output;
    EXPECT_FALSE(contains(run.output, "terminate called")) << run.output;
    if (run.exit_code == 1) {
      ++refused;
      EXPECT_TRUE(contains(run.output, "sixbar: internal error: ")) << run.output;
      if (fs::exists(out)) {
        EXPECT_TRUE(entries(out).empty()) << kb << " KB left " << entries(out).size() << " files";
      }
    }
  }
  EXPECT_GT(refused, 0) << "no limit was tight enough to test anything";
}

TEST(HostileCli, FitAndAnalyzeCheckTheirFolderFirstAndLeaveNoPartialFile) {
  const fs::path dir = scratch("fit");
  write_file(dir / "plain", "x");
  for (const std::string& command : {std::string("fit"), std::string("analyze " + kLinkage + "")}) {
    expect_bad_input(run_sixbar(command + " --out " + shell_quoted(dir / "plain" / "out")), "cannot write the output folder");
    expect_bad_input(run_sixbar(command + " --out /proc/sixbar-out"), "/proc/sixbar-out: cannot write the output folder");
  }
  ASSERT_EQ(run_sixbar("fit --out " + shell_quoted(dir / "ok")).exit_code, 0);
  EXPECT_EQ(entries(dir / "ok"),
            (std::vector<std::string>{"functions.json", "joint_functions.svg", "samples.csv", "wrist_path.svg"}));
}

// A tiny complete set by monodromy, and its checkpoint.
CommandRun tiny_generic(const fs::path& out, int orbits, const std::string& extra = "") {
  return run_sixbar("generic --out " + shell_quoted(out) + " --threads 2 --seed 3 --quiet --target-orbits " +
                    std::to_string(orbits) + " " + extra);
}

TEST(HostileCli, GenericNeverReplacesMoreCompleteWorkSilently) {
  const fs::path dir = scratch("generic");
  // --out an existing folder: refused before the run (it used to fail after it, leaving out.tmp).
  fs::create_directories(dir / "folder");
  expect_bad_input(tiny_generic(dir / "folder", 2), "folder: cannot write the file: it is a folder");
  EXPECT_TRUE(entries(dir).size() == 1u);
  write_file(dir / "plain", "x");
  expect_bad_input(tiny_generic(dir / "plain" / "set.sxs", 2), "cannot write");

  const fs::path out = dir / "set.sxs", checkpoint = dir / "set.sxs.checkpoint";
  // 24 orbits: far more than a run resumed to a target of 1 reaches (a few orbits past its target at most).
  ASSERT_EQ(tiny_generic(out, 24).exit_code, 0);
  const std::size_t complete = synthesis::load_generic_set(out).orbits();
  ASSERT_GE(complete, 24u);
  const std::string checkpoint_bytes = read_file(checkpoint);
  // A fresh run would overwrite the checkpoint a run could resume from: refused without --force.
  expect_bad_input(tiny_generic(out, 1), "a checkpoint of an earlier run is there: continue it with --resume");
  EXPECT_EQ(read_file(checkpoint), checkpoint_bytes);
  EXPECT_EQ(synthesis::load_generic_set(out).orbits(), complete);
  // A resumed run that ends with fewer orbits than the set at --out does not replace it: here the
  // checkpoint of a small run in place of the 24-orbit one, resumed to a target of 1.
  const fs::path small = dir / "small.sxs";
  ASSERT_EQ(tiny_generic(small, 1).exit_code, 0);
  fs::copy_file(dir / "small.sxs.checkpoint", checkpoint, fs::copy_options::overwrite_existing);
  const std::size_t resumed_orbits = synthesis::load_generic_set(small).orbits();
  ASSERT_LT(resumed_orbits, complete);
  const CommandRun resumed = tiny_generic(out, 1, "--resume");
  expect_bad_input(resumed, "set.sxs: not replaced: it holds a target_reached set of " + std::to_string(complete));
  EXPECT_TRUE(contains(resumed.output, "state is kept in " + checkpoint.string())) << resumed.output;
  EXPECT_EQ(synthesis::load_generic_set(out).orbits(), complete);
  EXPECT_TRUE(fs::exists(checkpoint));
  // --force says start over: then the smaller set replaces it.
  ASSERT_EQ(tiny_generic(out, 1, "--force").exit_code, 0);
  EXPECT_LT(synthesis::load_generic_set(out).orbits(), complete);
  // No temporary file is left anywhere.
  for (const auto& name : entries(dir)) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
}

TEST(HostileCli, SynthesizeAndExportCheckTheirFolderBeforeTheWork) {
  const fs::path dir = scratch("synthesize");
  const fs::path set = dir / "set.sxs";
  ASSERT_EQ(tiny_generic(set, 2).exit_code, 0);
  const std::string tasks = std::string(SIXBAR_SOURCE_DIR) + "/examples/tasks.json";
  expect_bad_input(run_sixbar("synthesize " + shell_quoted(tasks) + " --generic " + shell_quoted(set) + " --out /proc/x"),
                   "/proc/x: cannot write the output folder");
  expect_bad_input(run_sixbar("export " + shell_quoted(set) + " --csv /proc/x"), "/proc/x: cannot write the output folder");
  // Degenerate task sets are refused up front instead of tracking every path to nothing.
  const fs::path zero = write_file(dir / "zero.json", R"({"phi": [0,0,0,0,0,0,0,0,0,0,0], "psi": [0,0,0,0,0,0,0,0,0,0,0]})");
  expect_bad_input(run_sixbar("synthesize " + shell_quoted(zero) + " --generic " + shell_quoted(set) + " --out " + shell_quoted(dir / "o")),
                   "zero.json: task positions 1 (0, 0) and 2 (0, 0) are the same position");
  const fs::path repeated = write_file(
      dir / "repeated.json",
      R"({"phi": [0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,6.383185307179586], "psi": [0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,0.1]})");
  expect_bad_input(run_sixbar("synthesize " + shell_quoted(repeated) + " --generic " + shell_quoted(set)),
                   "task positions 2 (0.1, 0.1) and 11");
  EXPECT_FALSE(fs::exists(dir / "o"));
  ASSERT_EQ(run_sixbar("export " + shell_quoted(set) + " --csv " + shell_quoted(dir / "csv")).exit_code, 0);
  EXPECT_EQ(entries(dir / "csv"), (std::vector<std::string>{"finite_solutions", "parameters.csv", "solutions.csv"}));
}

TEST(HostileCli, CorruptSetsAreRefusedByName) {
  const fs::path dir = scratch("corrupt");
  const fs::path good = dir / "set.sxs";
  ASSERT_EQ(tiny_generic(good, 2).exit_code, 0);
  const synthesis::GenericSet set = synthesis::load_generic_set(good);
  // Written with a valid checksum: only the reader's own checks can catch these.
  auto write_variant = [&](const std::string& name, const std::function<void(homotopy::SetFile&)>& edit) {
    homotopy::SetFile file = homotopy::read_set_file(good);
    edit(file);
    homotopy::write_set_file(dir / name, file);
    return dir / name;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  expect_bad_input(run_sixbar("verify " + shell_quoted(write_variant("nan.sxs", [&](homotopy::SetFile& f) {
                     f.complex_blocks["representatives"][3] = {nan, 0};
                   }))),
                   "nan.sxs: block 'representatives': entry 3 is not finite");
  expect_bad_input(run_sixbar("verify " + shell_quoted(write_variant("inf.sxs", [&](homotopy::SetFile& f) {
                     f.complex_blocks["parameters"][0] = {inf, 1};
                   }))),
                   "inf.sxs: block 'parameters': entry 0 is not finite");
  expect_bad_input(run_sixbar("verify " + shell_quoted(write_variant("order.sxs", [](homotopy::SetFile& f) {
                     f.header["group_order"] = 5;
                   }))),
                   "order.sxs: header: group_order: expected 6, found 5");
  expect_bad_input(run_sixbar("verify " + shell_quoted(write_variant("vars.sxs", [](homotopy::SetFile& f) {
                     f.header["variables"] = "ten";
                   }))),
                   "vars.sxs: header: variables: expected an unsigned integer");
  expect_bad_input(run_sixbar("verify " + shell_quoted(write_variant("status.sxs", [](homotopy::SetFile& f) {
                     f.header["status"] = "done";
                   }))),
                   "status.sxs: header: status: unknown status 'done'");
  // A header without "blocks" (an internal json exception before).
  std::string bytes = read_file(good);
  const std::string header = R"({"kind":"generic-solution-set"})";
  std::string broken = std::string(homotopy::kSetFileMagic, 8);
  const std::uint32_t version = homotopy::kSetFileVersion, length = static_cast<std::uint32_t>(header.size());
  broken.append(reinterpret_cast<const char*>(&version), 4).append(reinterpret_cast<const char*>(&length), 4) += header;
  const std::uint64_t sum = homotopy::fnv1a(broken.data(), broken.size());
  broken.append(reinterpret_cast<const char*>(&sum), 8);
  write_file(dir / "noblocks.sxs", broken);
  expect_bad_input(run_sixbar("verify " + shell_quoted(dir / "noblocks.sxs")), "noblocks.sxs: header: missing the list 'blocks'");
  expect_bad_input(run_sixbar("verify " + shell_quoted(dir)), ": is a folder, not a file");
  // A checkpoint with a valid checksum but a mistyped field is bad input on --resume.
  homotopy::SetFile checkpoint = homotopy::read_set_file(dir / "set.sxs.checkpoint");
  checkpoint.header["paths_tracked"] = "many";
  homotopy::write_set_file(dir / "bad.sxs.checkpoint", checkpoint);
  expect_bad_input(run_sixbar("generic --resume --quiet --out " + shell_quoted(dir / "bad.sxs")),
                   "bad.sxs.checkpoint: malformed checkpoint header");
  EXPECT_EQ(synthesis::load_generic_set(good).orbits(), set.orbits());
}

TEST(HostileCli, NonsenseInJsonInputsIsRefusedByName) {
  const fs::path dir = scratch("json");
  const std::string magpie = read_file(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json");
  auto motion_with = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = magpie;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return shell_quoted(write_file(dir / name, text));
  };
  expect_bad_input(run_sixbar("fit --motion " + motion_with("z.json", "\"orders\": {", "\"orders\": {\"Z\": 1, ") +
                              " --out " + shell_quoted(dir / "o")),
                   "z.json: orders: unknown field 'Z'");
  expect_bad_input(run_sixbar("fit --motion " + motion_with("chain.json", "\"type\"", "\"extra\": 1, \"type\"") +
                              " --out " + shell_quoted(dir / "o")),
                   "chain.json: chain: unknown field 'extra'");
  expect_bad_input(run_sixbar("fit --motion " + motion_with("dup.json", "\"type\"", "\"l1\": 9, \"type\"") +
                              " --out " + shell_quoted(dir / "o")),
                   "dup.json: chain: the key 'l1' appears twice");
  expect_bad_input(run_sixbar("fit --motion " + motion_with("order.json", "\"D\": 6", "\"D\": 1000000000000") +
                              " --out " + shell_quoted(dir / "o")),
                   "order.json: orders.D: the integer 1000000000000 is too large");
  expect_bad_input(run_sixbar("fit --motion " + motion_with("psi.json", "\"psi_D\": [-0.346448", "\"psi_D\": [1e300") +
                              " --out " + shell_quoted(dir / "o")),
                   "psi.json: wrist_angle.psi_D[0]: 1e+300 rad is not a joint angle");
  expect_bad_input(run_sixbar("fit --motion " + shell_quoted(dir) + " --out " + shell_quoted(dir / "o")), "is a folder, not a file");
  EXPECT_FALSE(fs::exists(dir / "o"));

  const std::string linkage = read_file(std::string(SIXBAR_SOURCE_DIR) + "/examples/linkage.json");
  const std::string with_a = "{\"A\": [0, 0], " + linkage.substr(linkage.find('{') + 1);
  expect_bad_input(run_sixbar("analyze " + shell_quoted(write_file(dir / "a.json", with_a)) + " --out " + shell_quoted(dir / "o")),
                   "a.json: unknown field 'A' (known: C, D, F, G, H)");
  const std::string far = R"({"C": [0.25, -0.08], "D": [1.04, 0.2], "F": [0.46, 0.72], "G": [0.41, 1.54], "H": [1e308, 0]})";
  expect_bad_input(run_sixbar("analyze " + shell_quoted(write_file(dir / "far.json", far))), "far.json: H: (1e+308, 0) lies farther");
  const fs::path tasks = write_file(dir / "tasks.json", R"({"phi": [0,1,2,3,4,5,6,7,8,9,10], "psi": [0,1,2,3,4,5,6,7,8,9,10], "note": 1})");
  expect_bad_input(run_sixbar("analyze " + kLinkage + " --tasks " + shell_quoted(tasks)), "tasks.json: unknown field 'note' (known: phi, psi, joint");
  const fs::path short_tasks = write_file(dir / "short.json", R"({"phi": [0, 1], "psi": [0, 1]})");
  expect_bad_input(run_sixbar("analyze " + kLinkage + " --tasks " + shell_quoted(short_tasks)),
                   "short.json: phi: expected 11 task positions");
  const fs::path huge = write_file(
      dir / "functions.json",
      R"({"joints": {"A": {"order": 1, "constant": 0, "cos": [1e308], "sin": [1e308]}, "B": {"order": 0, "constant": 0, "cos": [], "sin": []}, "C": {"order": 0, "constant": 0, "cos": [], "sin": []}, "D": {"order": 0, "constant": 0, "cos": [], "sin": []}}})");
  expect_bad_input(run_sixbar("analyze " + kLinkage + " --functions " + shell_quoted(huge) + " --joint A"),
                   "functions.json: joints.A: |constant| + sum of |cos| and |sin| is inf rad");
}

}  // namespace
}  // namespace sixbar

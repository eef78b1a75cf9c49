// `sixbar verify` run as a user would: a small set made by `sixbar generic` passes, against itself too;
// sets with a wrong representative, a repeated orbit or a degenerate orbit (written with a valid checksum,
// so only the checks can catch them) fail, naming the check; sets at other parameters are not compared.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "mechanism/symmetry.h"
#include "synthesis/generic_set.h"

namespace sixbar {
namespace {

namespace fs = std::filesystem;
using test::run_sixbar;

std::string quoted(const fs::path& p) {
  std::string s = "'";  // built by appends: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary
  s += p.string();
  s += "'";
  return s;
}

// A few orbits by monodromy (well under a second); made once for the suite.
class VerifyCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::scratch_dir("verify_cli_test", "sets");
    auto r = run_sixbar("generic --out " + quoted(dir_ / "set.sxs") +
                        " --threads 2 --seed 3 --target-orbits 6 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_.parent_path()); }
  static fs::path set_path() { return dir_ / "set.sxs"; }
  static synthesis::GenericSet set() { return synthesis::load_generic_set(set_path()); }
  // Writes a modified copy; save_generic_set gives it a valid checksum.
  static fs::path write(const std::string& name, const synthesis::GenericSet& s) {
    synthesis::save_generic_set(dir_ / name, s);
    return dir_ / name;
  }
  static inline fs::path dir_;
};

TEST_F(VerifyCli, SmallSetPassesAlsoAgainstItself) {
  const synthesis::GenericSet s = set();
  ASSERT_GE(s.orbits(), 6u);
  auto r = run_sixbar("verify " + quoted(set_path()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(s.solutions()) + " solutions"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verified"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("FAILED"), std::string::npos) << r.output;

  r = run_sixbar("verify " + quoted(set_path()) + " --against " + quoted(set_path()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("same parameters"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 orbits only in"), std::string::npos) << r.output;

  r = run_sixbar("verify " + quoted(set_path()) + " --against " + quoted(set_path()) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(r.output);
  EXPECT_TRUE(report["passed"].get<bool>());
  EXPECT_EQ(report["orbits"].get<std::size_t>(), s.orbits());
  EXPECT_EQ(report["solutions"].get<std::size_t>(), s.solutions());
  EXPECT_LT(report["residual"]["max"].get<double>(), 1e-9);
  EXPECT_GE(report["condition"]["max"].get<double>(), 1.0);
  EXPECT_EQ(report["duplicates"]["orbits"].get<std::size_t>(), 0u);
  EXPECT_TRUE(report["against"]["only_in_set"].empty());
  EXPECT_TRUE(report["against"]["only_in_other"].empty());
}

TEST_F(VerifyCli, ChangedRepresentativeFailsResidualAndDiffers) {
  synthesis::GenericSet s = set();
  s.representatives[10 * 2 + 1] += 1e-3;  // orbit 2's D
  const fs::path bad = write("changed.sxs", s);
  auto r = run_sixbar("verify " + quoted(bad));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("failed check: residual"), std::string::npos) << r.output;

  r = run_sixbar("verify " + quoted(bad) + " --against " + quoted(set_path()) + " --json");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const auto report = nlohmann::json::parse(r.output.substr(0, r.output.rfind('}') + 1));
  EXPECT_EQ(report["against"]["only_in_set"], nlohmann::json::array({2}));
  EXPECT_EQ(report["against"]["only_in_other"], nlohmann::json::array({2}));
  EXPECT_EQ(report["failed"], nlohmann::json::array({"residual", "against"}));
  EXPECT_NE(r.output.find("failed checks: residual, against"), std::string::npos) << r.output;
}

TEST_F(VerifyCli, RepeatedOrbitFailsDuplicates) {
  synthesis::GenericSet s = set();
  // Orbit 1 stored again through another member (sigma x): the same orbit under a second representative.
  mechanism::Unknowns x;
  std::copy(s.representatives.begin() + 10, s.representatives.begin() + 20, x.begin());
  const mechanism::Unknowns y = mechanism::sigma(x);
  s.representatives.insert(s.representatives.end(), y.begin(), y.end());
  const fs::path bad = write("repeated.sxs", s);
  auto r = run_sixbar("verify " + quoted(bad));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("failed check: duplicates"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 orbits repeat an earlier orbit (6 solutions)"), std::string::npos) << r.output;
  // Orbit by orbit it is the same set as the original.
  r = run_sixbar("verify " + quoted(set_path()) + " --against " + quoted(bad));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST_F(VerifyCli, DegenerateOrbitFailsOrbits) {
  synthesis::GenericSet s = set();
  std::vector<homotopy::Complex> x(s.representatives.begin(), s.representatives.begin() + 10);
  x[4] = x[3];  // H = G: kappa1 and kappa2 are undefined
  x[9] = x[8];
  s.representatives.insert(s.representatives.end(), x.begin(), x.end());
  auto r = run_sixbar("verify " + quoted(write("degenerate.sxs", s)));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("1 degenerate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("failed checks: residual, orbits"), std::string::npos) << r.output;
}

TEST_F(VerifyCli, OtherParametersOrBadFilesAreRefused) {
  synthesis::GenericSet s = set();
  s.parameters[0] *= 1.0 + 1e-9;
  const fs::path moved = write("moved.sxs", s);
  auto r = run_sixbar("verify " + quoted(set_path()) + " --against " + quoted(moved));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("other parameters"), std::string::npos) << r.output;

  fs::copy_file(set_path(), dir_ / "torn.sxs", fs::copy_options::overwrite_existing);
  fs::resize_file(dir_ / "torn.sxs", fs::file_size(dir_ / "torn.sxs") - 3);
  r = run_sixbar("verify " + quoted(dir_ / "torn.sxs"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("torn.sxs"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sixbar

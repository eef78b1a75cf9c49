// The synthesis layer: start pairs, the generic set and its file, and synthesis of planted tasks.
#include <algorithm>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "homotopy/solution_store.h"
#include "io/input_error.h"
#include "support/planting.h"
#include "mechanism/symmetry.h"
#include "mechanism/synthesis_system.h"
#include "synthesis/generic_set.h"
#include "support/planted_preimage.h"
#include "synthesis/start_pair.h"
#include "synthesis/synthesize.h"
#include "synthesis/verify_generic_set.h"
#include "test_support.h"

namespace sixbar::synthesis {
namespace {

using testing::as_parameters;
using testing::small_generic_set;


mechanism::Unknowns as_unknowns(const Complex* x) {
  mechanism::Unknowns u;
  std::copy(x, x + 10, u.begin());
  return u;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("sixbar-synthesis-" + std::to_string(::getpid()) + "-" + name);
}

TEST(StartPair, SolvesTheSystemAtItsParameters) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    StartPair pair = random_start_pair(seed);
    ASSERT_EQ(pair.x.size(), 10u);
    ASSERT_EQ(pair.parameters.size(), 40u);
    EXPECT_LT(mechanism::relative_residual(as_unknowns(pair.x.data()), as_parameters(pair.parameters)), 1e-12)
        << "seed " << seed;
  }
}


TEST(GenericSet, MonodromyOrbitsSolveTheSystemAndAreDistinct) {
  GenericSet set = small_generic_set(12);
  EXPECT_EQ(set.status, GenericSetStatus::kTargetReached);
  ASSERT_GE(set.orbits(), 12u);
  std::vector<Complex> all = expand_orbits(set);
  homotopy::SolutionStore distinct(10, 1e-6);
  for (std::size_t i = 0; i < set.solutions(); ++i) {
    EXPECT_LT(mechanism::relative_residual(as_unknowns(&all[10 * i]), as_parameters(set.parameters)), 1e-9);
    EXPECT_TRUE(distinct.insert(&all[10 * i]).second) << "solution " << i << " repeats";
  }
}

// OrbitExpander: images that the rational maps computed inaccurately (here: of a representative moved by
// 1e-9, still a solution to 1e-9) are refined onto solutions; the images of a wrong representative (moved
// by 1e-3) are left as the maps give them, so that a comparison of sets cannot match a wrong orbit.
TEST(GenericSet, OrbitExpanderRefinesInaccurateImagesOnly) {
  const StartPair pair = random_start_pair(7);
  const OrbitExpander expander(pair.parameters);
  const mechanism::StephensonGroupAction group;
  const auto p = as_parameters(pair.parameters);
  for (double shift : {1e-9, 1e-3}) {
    std::vector<Complex> x = pair.x;
    x[1] += shift;
    std::vector<Complex> raw(60), refined(60);
    ASSERT_TRUE(group.orbit(x.data(), raw.data()));
    ASSERT_EQ(expander.expand(x.data(), refined.data()), 6);
    EXPECT_EQ(std::vector<Complex>(refined.begin(), refined.begin() + 10), x);  // the representative as it is
    for (int k = 1; k < 6; ++k) {
      const double r_raw = mechanism::relative_residual(as_unknowns(&raw[10 * k]), p);
      const double r = mechanism::relative_residual(as_unknowns(&refined[10 * k]), p);
      EXPECT_GT(r_raw, 1e-10);
      if (shift < 1e-6) {
        EXPECT_LT(r, 1e-13) << "member " << k;
      } else {
        EXPECT_EQ(r, r_raw) << "member " << k;
      }
    }
  }
}

// A representative above expand()'s 1e-6 that is an exact solution rounded to double (a stored orbit of a
// 2-thread task-space set, tests/data/rounding-limited-orbit.json): its images are refined like any other,
// and the set passes verify's residual check. Unrefined, two images stay at 3.4e-6 and fail it.
TEST(GenericSet, ImagesOfARoundingLimitedRepresentativeAreRefined) {
  std::ifstream in(std::string(SIXBAR_SOURCE_DIR) + "/tests/data/rounding-limited-orbit.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  auto complexes = [](const nlohmann::json& rows) {
    std::vector<Complex> out;
    for (const auto& v : rows) out.emplace_back(v[0].get<double>(), v[1].get<double>());
    return out;
  };
  GenericSet set;
  set.parameters = complexes(j["parameters"]);
  set.representatives = complexes(j["representative"]);
  set.task_space = true;
  const auto p = as_parameters(set.parameters);
  const OrbitExpander expander(set.parameters);
  ASSERT_GT(mechanism::relative_residual(as_unknowns(set.representatives.data()), p), 1e-6);
  EXPECT_TRUE(expander.rounding_limited(set.representatives.data()));

  const mechanism::StephensonGroupAction group;
  std::vector<Complex> raw(60), members(60);
  ASSERT_TRUE(group.orbit(set.representatives.data(), raw.data()));
  ASSERT_EQ(expander.expand(set.representatives.data(), members.data()), 6);
  int raw_above = 0;
  for (int k = 1; k < 6; ++k) {
    raw_above += mechanism::relative_residual(as_unknowns(&raw[10 * k]), p) > 1e-6;
    const double r = mechanism::relative_residual(as_unknowns(&members[10 * k]), p);
    EXPECT_TRUE(r <= 1e-6 || expander.rounding_limited(&members[10 * k])) << "member " << k << ": " << r;
  }
  EXPECT_GT(raw_above, 0);  // the case needs the refinement
  VerifyOptions verify;
  verify.conditions = false;
  EXPECT_EQ(verify_generic_set(set, verify).residuals_above_tolerance, 0u);
  // A wrong point is no rounded solution.
  std::vector<Complex> wrong = set.representatives;
  wrong[2] *= 1.0 + 1e-9;
  EXPECT_FALSE(expander.rounding_limited(wrong.data()));
}

TEST(GenericSet, FileRoundTripAndExport) {
  GenericSet set = small_generic_set(4);
  auto path = temp_file("set.sxs");
  save_generic_set(path, set);
  GenericSet back = load_generic_set(path);
  EXPECT_EQ(back.parameters, set.parameters);
  EXPECT_EQ(back.representatives, set.representatives);
  EXPECT_EQ(back.status, set.status);

  auto dir = temp_file("export");
  export_generic_set(back, dir);
  std::ifstream csv(dir / "solutions.csv");
  std::string line;
  std::size_t rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 19);
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, set.solutions());
  std::ifstream params(dir / "parameters.csv");
  std::getline(params, line);
  std::getline(params, line);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 79);

  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 3);
  EXPECT_THROW(load_generic_set(path), io::InputError);
  std::filesystem::remove(path);
  std::filesystem::remove_all(dir);
}

// The planted linkage is among the physical solutions of its own task. The generic set is small, so
// the planted linkage's own path is added to it: its preimage at the generic parameters, found by
// tracking the linkage from the task there along the arc that synthesis then tracks back (gamma and
// 1 / gamma trace one arc; another arc may permute the endpoints, which only a complete set absorbs).
TEST(Synthesis, FindsPlantedLinkages) {
  GenericSet generic = small_generic_set(10);
  std::mt19937_64 rng(2024);
  int found = 0, cases = 3;
  for (int c = 0; c < cases; ++c) {
    auto planted = mechanism::plant_task(rng);
    ASSERT_TRUE(planted.has_value());
    mechanism::Parameters task = mechanism::task_parameters(planted->tasks);
    mechanism::Unknowns x = planted->linkage.unknowns();
    ASSERT_LT(mechanism::relative_residual(x, task), 1e-10);

    SynthesisOptions options;
    options.threads = 2;
    options.seed = static_cast<std::uint64_t>(c + 1);
    // The task is rounded to double, and the planted solution is badly conditioned (1e8 to 1e12): the
    // exact solution of the rounded task, refined in double-double, is what synthesis must return.
    const PlantedPreimage planted_path = planted_preimage(task, planted->linkage, generic, options.seed);
    const homotopy::PathResult& exact = planted_path.at_task;
    ASSERT_TRUE(homotopy::is_success(exact.code));
    const homotopy::PathResult& pre = planted_path.preimage;
    ASSERT_TRUE(homotopy::is_success(pre.code)) << homotopy::to_string(pre.code);
    GenericSet with_planted = generic;
    with_planted.representatives.insert(with_planted.representatives.end(), pre.x.begin(), pre.x.end());

    SynthesisResult result = synthesize(task, with_planted, options);
    EXPECT_EQ(result.summary.paths, with_planted.orbits());
    double best = 1e300;
    for (const auto& s : result.linkages) {
      const auto& L = s.linkage;
      const mechanism::Linkage P = planted_path.linkage();
      double d = std::max({std::abs(L.C - P.C), std::abs(L.D - P.D), std::abs(L.F - P.F), std::abs(L.G - P.G),
                           std::abs(L.H - P.H)});
      best = std::min(best, d);
      EXPECT_LT(s.residual, 1e-8);
    }
    EXPECT_LT(best, 1e-8) << "case " << c << ": planted linkage (condition " << exact.condition
                          << ") not among " << result.summary.physical << " physical solutions; paths "
                          << result.summary.paths << ", finite " << result.summary.finite_nonsingular << ", infinity "
                          << result.summary.at_infinity << ", singular " << result.summary.singular << ", failed "
                          << result.summary.failed;
    if (best < 1e-8) ++found;
    // The physical solutions come in labelled pairs (sigma) and each is a real linkage.
    EXPECT_EQ(result.summary.physical % 2, 0u);
  }
  EXPECT_EQ(found, cases);
}

}  // namespace
}  // namespace sixbar::synthesis

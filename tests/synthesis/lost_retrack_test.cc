// The lost paths' retrack (synthesis/final_stretch.h, lost_retrack): a path that the careful steps of the
// final stretch lead into a nearly singular point, in every member of its orbit, reaches its physical
// solution with the jump tracker's conservative steps. The case is planted case 17 of the 20-case bench
// from the set at the base point with equally spaced Q_j, kept as one orbit with its route
// (tests/data/lost-orbit-case17.json); without the pass its synthesis ends with no physical solution.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mechanism/task_positions.h"
#include "synthesis/generic_set.h"
#include "synthesis/synthesize.h"

namespace sixbar::synthesis {
namespace {

std::vector<Complex> complexes(const nlohmann::json& rows) {
  std::vector<Complex> out;
  for (const auto& v : rows) out.emplace_back(v[0].get<double>(), v[1].get<double>());
  return out;
}

TEST(LostRetrack, ConservativeStepsReachTheSolutionTheCarefulStepsMiss) {
  std::ifstream in(std::string(SIXBAR_SOURCE_DIR) + "/tests/data/lost-orbit-case17.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  GenericSet set;
  set.parameters = complexes(j["parameters"]);
  set.representatives = complexes(j["representative"]);
  set.task_space = true;
  set.status = GenericSetStatus::kSaturated;
  mechanism::TaskPositions tasks;
  for (int k = 0; k < mechanism::kTaskPositions; ++k) {
    tasks.phi[k] = j["phi"][k].get<double>();
    tasks.psi[k] = j["psi"][k].get<double>();
  }
  SynthesisOptions options;
  options.threads = 1;
  options.seed = j["route_seed"].get<std::uint64_t>();
  options.route_candidates = 1;
  const SynthesisResult r = synthesize(mechanism::task_parameters(tasks), set, options);
  EXPECT_EQ(r.summary.lost_retracked, 1u);
  EXPECT_EQ(r.summary.lost_rescued, 1u);
  EXPECT_EQ(r.summary.singular, 0u);
  EXPECT_EQ(r.summary.physical, 6u);  // the orbit's six members are linkages
  for (const auto& l : r.linkages) EXPECT_LT(l.condition, 1e13);
}

}  // namespace
}  // namespace sixbar::synthesis

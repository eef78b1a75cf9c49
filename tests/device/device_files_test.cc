// The device stage's files: generator.json and device.json written and read back, and refused with the
// file and key named (docs/generator-file.md, docs/device.md).
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "device_test_support.h"
#include "io/device_file.h"
#include "io/generator_file.h"
#include "io/input_error.h"
#include "io/motion_file.h"
#include "trajectory/joint_function_fit.h"

namespace sixbar::io {
namespace {

namespace fs = std::filesystem;

// A scratch folder for this process, removed when it exits.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("sixbar_device_files_test_" + std::to_string(::getpid()));
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

fs::path scratch_file(const std::string& name) {
  static Scratch scratch;
  fs::create_directories(scratch.dir);
  return scratch.dir / name;
}

GeneratorFile sample_generator() {
  GeneratorFile g;
  g.joint = trajectory::Joint::C;
  g.linkage = {{0.3, 0.2}, {1.2, 0.8}, {1.6, 0.1}, {0.9, 1.4}, {1.5, 1.2}};
  g.phi_start = 0.35;
  g.psi_start = -0.52;
  g.target = trajectory::FourierSeries(-0.8, {0.1, 0.2}, {0.3, -0.4});
  g.tasks.phi.assign(11, 0.0);
  g.tasks.psi.assign(11, 0.0);
  for (int j = 1; j < 11; ++j) g.tasks.phi[std::size_t(j)] = 0.5 * j, g.tasks.psi[std::size_t(j)] = 0.01 * j;
  g.crank_fully_rotates = true;
  g.k = 9;
  g.defects = {false, true, false, 2};
  g.structural_error = 0.0012;
  g.structural_error_at_tasks = 1e-12;
  g.transmission_min = 0.61;
  g.transmission_max = 2.4;
  g.link_length_ratio = 6.1;
  return g;
}

std::string refusal(const Json& json, const std::string& origin = "gen.json") {
  try {
    parse_generator(json, origin);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(GeneratorFile, RoundTripsEveryField) {
  const fs::path path = scratch_file("generator.json");
  write_generator_file(path, sample_generator());
  const GeneratorFile g = read_generator_file(path);
  const GeneratorFile e = sample_generator();
  EXPECT_EQ(g.joint, e.joint);
  EXPECT_EQ(g.linkage.H, e.linkage.H);
  EXPECT_EQ(g.phi_start, e.phi_start);
  EXPECT_EQ(g.target.b(), e.target.b());
  EXPECT_EQ(g.tasks.phi, e.tasks.phi);
  EXPECT_EQ(g.k, 9);
  EXPECT_TRUE(g.defects.branch);
  EXPECT_EQ(g.defects.unreached, 2);
  EXPECT_EQ(g.transmission_max, 2.4);
  EXPECT_EQ(g.link_length_ratio, 6.1);
}

TEST(GeneratorFile, RefusesUnknownMissingAndNonFiniteNamingTheKey) {
  const Json good = generator_to_json(sample_generator());
  EXPECT_EQ(refusal(good), "(accepted)");
  Json j = good;
  j["defects"]["cusp"] = true;
  EXPECT_EQ(refusal(j).rfind("gen.json: defects: unknown field 'cusp' (known: ", 0), 0u) << refusal(j);
  j = good;
  j["linkage"]["E"] = {0, 0};
  EXPECT_EQ(refusal(j).rfind("gen.json: linkage: unknown field 'E' (known: ", 0), 0u) << refusal(j);
  j = good;
  j.erase("target");
  EXPECT_EQ(refusal(j), "gen.json: missing field 'target'");
  j = good;
  j["transmission"].erase("max");
  EXPECT_EQ(refusal(j), "gen.json: transmission: missing field 'max'");
  j = good;
  j["linkage"]["G"] = j["linkage"]["D"];  // G on D: link DG has zero length
  EXPECT_NE(refusal(j).find("gen.json: linkage: degenerate linkage: link DG"), std::string::npos) << refusal(j);
  j = good;
  j["joint"] = "E";
  EXPECT_NE(refusal(j).find("gen.json.joint"), std::string::npos) << refusal(j);
  j = good;
  j["format"] = "sixbar-generator/2";
  EXPECT_NE(refusal(j).find("gen.json: format"), std::string::npos);
  j = good;
  j["target"]["cos"] = {0.1};
  EXPECT_NE(refusal(j).find("gen.json: target.cos"), std::string::npos) << refusal(j);
  // JSON has no NaN; 1e999 is its infinity, refused while parsing with the file's name.
  const fs::path path = scratch_file("infinite.json");
  std::string text = good.dump();
  text.replace(text.find("\"phi_start\":0.35"), 16, "\"phi_start\":1e999");
  std::ofstream(path) << text;
  try {
    read_generator_file(path);
    ADD_FAILURE() << "accepted 1e999";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

GeneratorFile refined_generator() {
  GeneratorFile g = sample_generator();
  GeneratorRefinement& r = g.refined.emplace();
  r.linkage = {{0.31, 0.2}, {1.2, 0.81}, {1.6, 0.1}, {0.9, 1.41}, {1.5, 1.2}};
  r.phi_start = 0.36;
  r.psi_start = -0.51;
  r.structural_error = 0.0007;
  r.rms_error = 0.0003;
  r.transmission_min = 0.6;
  r.transmission_max = 2.5;
  r.link_length_ratio = 6.3;
  r.meet_phi = {0, 0.7, 1.9, 3.3};
  r.meet_psi = {0, 0.02, -0.01, 0.05};
  r.iterations = 17;
  return g;
}

TEST(GeneratorFile, RoundTripsARefinementAndBuildsIt) {
  const fs::path path = scratch_file("refined.json");
  write_generator_file(path, refined_generator());
  const GeneratorFile g = read_generator_file(path);
  ASSERT_TRUE(g.refined.has_value());
  const GeneratorFile expected = refined_generator();
  const GeneratorRefinement& e = *expected.refined;
  EXPECT_EQ(g.refined->linkage.G, e.linkage.G);
  EXPECT_EQ(g.refined->meet_phi, e.meet_phi);
  EXPECT_EQ(g.refined->meet_psi, e.meet_psi);
  EXPECT_EQ(g.refined->iterations, 17);
  EXPECT_EQ(g.refined->transmission_max, 2.5);
  EXPECT_EQ(g.built_linkage().C, e.linkage.C);
  EXPECT_EQ(g.built_phi_start(), 0.36);
  EXPECT_EQ(g.built_psi_start(), -0.51);
  EXPECT_EQ(g.built_structural_error(), 0.0007);
  EXPECT_EQ(g.structural_error, 0.0012);  // the synthesized one's, kept
  const GeneratorFile plain = sample_generator();
  EXPECT_EQ(plain.built_linkage().C, plain.linkage.C);
  EXPECT_FALSE(generator_to_json(plain).contains("refined"));
}

TEST(GeneratorFile, RefusesABadRefinementNamingTheKey) {
  const Json good = generator_to_json(refined_generator());
  EXPECT_EQ(refusal(good), "(accepted)");
  Json j = good;
  j["refined"]["gain"] = 1;
  EXPECT_EQ(refusal(j).rfind("gen.json: refined: unknown field 'gain' (known: ", 0), 0u) << refusal(j);
  j = good;
  j["refined"]["meets"]["phi"] = {0.0, 0.7, 0.5, 3.3};
  EXPECT_EQ(refusal(j), "gen.json: refined: meets.phi[2]: expected angles increasing from 0");
  j = good;
  j["refined"]["meets"]["psi"] = {0.0, 0.1};
  EXPECT_NE(refusal(j).find("gen.json: refined: meets: phi and psi differ in length"), std::string::npos) << refusal(j);
  j = good;
  j["refined"]["meets"]["phi"][0] = 0.1;
  EXPECT_EQ(refusal(j), "gen.json: refined: meets: the first meeting point must be (0, 0)");
  j = good;
  j["refined"]["linkage"]["G"] = j["refined"]["linkage"]["D"];
  EXPECT_NE(refusal(j).find("gen.json: refined: linkage: degenerate linkage"), std::string::npos) << refusal(j);
  j = good;
  j["refined"].erase("psi_start");
  EXPECT_EQ(refusal(j), "gen.json: refined: missing field 'psi_start'");
}

TEST(DeviceFile, RoundTripsADevice) {
  const trajectory::Motion motion = read_motion_file(std::string(SIXBAR_SOURCE_DIR) + "/data/magpie/motion.json");
  const trajectory::JointFunctionFit fit = trajectory::fit_joint_functions(motion);
  std::array<device::GeneratorDesign, 4> designs;
  for (trajectory::Joint j : trajectory::kJoints) {
    designs[std::size_t(j)] = device::testing::planted_generator(j).design;
    designs[std::size_t(j)].target = fit.functions[j];
  }
  device::PackagingOptions o;
  o.min_transmission = 0;
  device::Device d = device::package_device(motion, designs, o).device;
  d[trajectory::Joint::B].placement.angle = 0.25;
  d[trajectory::Joint::D].transmission = {device::TransmissionKind::kPulley, 2.0, -1};
  const fs::path path = scratch_file("device.json");
  write_device_file(path, d, {1.8, 0.35});
  const DeviceFile back = read_device_file(path);
  EXPECT_EQ(back.packaging.min_transmission, 0.35);
  EXPECT_EQ(back.device.crank.layer_pitch, d.crank.layer_pitch);
  EXPECT_EQ(back.device.motion.wrist.size(), 8u);
  for (trajectory::Joint j : trajectory::kJoints) {
    const device::GeneratorUnit &a = back.device[j], &b = d[j];
    EXPECT_EQ(a.linkage.G, b.linkage.G);
    EXPECT_EQ(a.scale, b.scale);
    EXPECT_EQ(a.placement.angle, b.placement.angle);
    EXPECT_EQ(a.placement.layer, b.placement.layer);
    EXPECT_EQ(a.transmission.kind, b.transmission.kind);
    EXPECT_EQ(a.transmission.ratio, b.transmission.ratio);
    EXPECT_EQ(a.transmission.sign, b.transmission.sign);
    EXPECT_EQ(a.phi_start, b.phi_start);
  }
}

}  // namespace
}  // namespace sixbar::io

#pragma once
// What `sixbar design` gathers from its stages, and the report and summary made from it.
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "candidates/table4.h"
#include "device/packaging.h"
#include "device/simulation.h"
#include "io/generator_file.h"
#include "trajectory/joint_function_fit.h"
#include "trajectory/motion.h"

namespace sixbar::app {

// One joint's chosen generator and the Table 4 counts of the task-position set it came from.
struct JointDesign {
  io::GeneratorFile generator;
  candidates::Table4 table4;
};

// Reads FOLDER/generator.json and FOLDER/table4.json as the generator stage wrote them.
JointDesign read_joint_design(const std::filesystem::path& folder, trajectory::Joint joint);

struct DesignRecord {
  std::filesystem::path motion_path;
  std::string motion_fingerprint;  // io::file_fingerprint of the motion file
  bool builtin_magpie = false;  // the paper's own numbers are shown beside sixbar's
  trajectory::Motion motion;
  trajectory::JointFunctionFit fit;
  std::array<JointDesign, 4> joints;
  std::optional<device::Packaging> packaging;
  std::optional<device::SimulationResult> simulation;  // when the packaging succeeded
};

void write_design_report(const std::filesystem::path& path, const DesignRecord& record);
void print_design_summary(const DesignRecord& record);

}  // namespace sixbar::app

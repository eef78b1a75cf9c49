#pragma once
// A ReportInput from synthetic but consistent data, for the report's tests: the magpie's fitted joint
// functions and rigid chain (data/magpie/motion.json), the paper's printed tables
// (data/magpie/paper-tables.json), and four planted Stephenson II linkages standing in for the chosen
// generators, each turned through the animation's crank angles.
#include "report/report_input.h"

namespace sixbar::report::test {

inline constexpr int kAnimationFrames = 72;

ReportInput synthetic_report();

}  // namespace sixbar::report::test

#pragma once
// What the report shows (paper §9): typed results of the other stages, gathered by `sixbar design`. Every
// part is optional; report.html says which parts are absent instead of failing. Lengths are in the
// motion's units (inches for the magpie), angles in radians; nothing here is computed by the report.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "io/linkage_drawing.h"
#include "io/svg.h"
#include "trajectory/fourier_series.h"
#include "trajectory/joint_functions.h"

namespace sixbar::report {

using Point2 = io::Point2;
using Point3 = std::array<double, 3>;

// Table 2: the fitted joint functions beside the paper's, indexed by trajectory::Joint.
struct CoefficientTable {
  std::array<std::optional<trajectory::FourierSeries>, 4> fitted, paper;
};

// One column of Table 4 (one joint). Any count may be unknown.
struct JointCounts {
  std::optional<long> linkage_solutions, design_candidates;
  std::array<std::optional<long>, 6> reaching_points;  // mechanisms reaching 11, 10, 9, 8, 7, 6 task points
  std::optional<long> fully_rotating;
  std::optional<double> synthesis_seconds, analysis_seconds;
};

struct CountsTable {
  std::array<std::optional<JointCounts>, 4> sixbar, paper;
};

struct NamedLength {
  std::string name;  // e.g. "AC (crank)"
  double length = 0;
};

struct NamedPoint {
  std::string name;  // e.g. "A (ground pivot)"
  Point2 at;
};

// One chosen generator (docs/generator-file.md) with its dimensions placed in the machine.
struct Generator {
  trajectory::Joint joint = trajectory::Joint::A;
  std::array<Point2, 5> linkage{};  // C, D, F, G, H with A = 0, B = 1 (its own frame), of the linkage built
  double phi_start = 0, psi_start = 0;
  int k = 0;                                // task points met in order on the working branch, as synthesized
  std::optional<double> structural_error;  // radians, of the linkage built (the refined one when refined)
  std::optional<double> synthesized_structural_error;  // before refinement, when it was refined
  std::optional<int> refined_meets;        // points where the refined linkage meets the target
  double transmission_min = 0, transmission_max = 0;  // radians
  std::vector<NamedLength> link_lengths;  // in the motion's units
  std::vector<NamedPoint> joints;         // every pivot in the initial configuration, the motion's units
  std::optional<io::LinkageSketch> drawing;  // Fig. 7: the linkage at its start, any frame
};

// A spatial path drawn in projections (Fig. 3, Fig. 9).
struct Path3 {
  std::string label;
  std::vector<Point3> points;
  std::string color = "black";
  bool as_points = false;  // markers instead of a line
  bool closed = false;     // the line returns to its first point
  double marker_radius = 2.5;  // pixels, for as_points
};

struct SpatialFigure {
  std::vector<Path3> paths;
};

// Fig. 4, one joint: its samples, its Fourier fit and the curve its generator produces, (phi, psi).
struct JointFunctionPlot {
  trajectory::Joint joint = trajectory::Joint::A;
  std::string samples_label = "samples";
  std::vector<Point2> samples, fit, generated;
};

// The error table.
struct JointError {
  trajectory::Joint joint = trajectory::Joint::A;
  double max_abs = 0, rms = 0;  // of psi - f over the crank turn, radians
};

struct ErrorTable {
  std::vector<JointError> joints;
  std::optional<double> wrist_max, wrist_rms;  // of the generated wrist against the target path
  std::vector<double> wrist_distances;         // at each W_i
  std::vector<double> wingtip_distances;       // at each V_i
};

// One frame of the animation: the chain's joints in space and each generator's joints in its own frame.
struct ChainFrame {
  Point3 shoulder{}, elbow{}, wrist{}, wingtip{};
};

struct GeneratorFrame {
  std::array<Point2, 7> joints{};  // A, B, C, D, F, G, H
};

struct GeneratorAnimation {
  trajectory::Joint joint = trajectory::Joint::A;
  std::vector<GeneratorFrame> frames;  // one per crank angle of the animation
};

struct Animation {
  std::vector<double> crank_angle;  // theta of each frame, over one turn
  std::vector<ChainFrame> chain;    // empty, or one per frame
  std::vector<GeneratorAnimation> generators;
};

// Drawings made elsewhere (io::SvgDocument::str(), e.g. io/device_figures.h): shown instead of the typed
// series of their figure. Trusted text, inlined as it is.
struct PrebuiltFigures {
  std::optional<std::string> wrist_path, joint_functions, linkages, wingtip_path;
};

struct NamedFigure {
  std::string title;
  std::string svg;  // io::SvgDocument::str()
};

struct ReportInput {
  std::string title = "sixbar design report";
  std::string units = "in";
  std::vector<std::string> notes;  // provenance lines: the motion file, the commands, the machine

  std::optional<CoefficientTable> table2;
  std::optional<CountsTable> table4;
  std::vector<Generator> generators;  // the chosen four (any subset)
  std::optional<SpatialFigure> wrist_path;    // Fig. 3
  std::vector<JointFunctionPlot> joint_functions;  // Fig. 4
  std::optional<SpatialFigure> wingtip_path;  // Fig. 9: the generated wingtip over the target
  std::optional<ErrorTable> errors;
  std::optional<Animation> animation;
  PrebuiltFigures prebuilt;
  std::vector<NamedFigure> more_figures;  // after the others, in a section of their own
};

}  // namespace sixbar::report

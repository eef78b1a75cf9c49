#pragma once
// The report's figures as HTML sections of inline SVG, drawn with io/svg.h and io/linkage_drawing.h:
// Fig. 3 (wrist path), Fig. 4 (joint functions), Fig. 7 (the four linkages), Fig. 9 (wingtip path).
#include <optional>
#include <string>
#include <vector>

#include "report/report_input.h"

namespace sixbar::report {

// The three views of the paper's Fig. 9: lateral (y-z), cephalad (x-z) and dorsal (x-y); y is the body's
// axis (the fixed axis of the shoulder's T joint), x the span, z up.
std::string spatial_figure_svg(const SpatialFigure& figure, const std::string& heading, const std::string& units);

// Each section draws the input's typed series, or shows its prebuilt drawing when there is one.
std::string wrist_path_section(const ReportInput& input);
std::string joint_functions_section(const ReportInput& input);
std::string linkages_section(const ReportInput& input);
std::string wingtip_path_section(const ReportInput& input);
std::string more_figures_section(const std::vector<NamedFigure>& figures);

}  // namespace sixbar::report

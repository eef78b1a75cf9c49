#pragma once
// The report's animation: the wing (shoulder, elbow, wrist, wingtip in three projections) and the chosen
// generators turning with the crank, as inline SVG driven by a small inline script and the frames as
// JSON in the page. report.html#frame=N shows frame N and stops; without it, the animation plays.
#include <optional>
#include <string>

#include "report/report_input.h"

namespace sixbar::report {

// The frames as JSON: {"theta": [..], "chain": [[[x,y,z] x 4] ..], "generators": [{"joint", "frames"}]}.
// Parts whose frame count differs from theta's are left out and named in `dropped`.
std::string animation_json(const Animation& animation, std::string* dropped);

std::string animation_section(const std::optional<Animation>& animation);

}  // namespace sixbar::report

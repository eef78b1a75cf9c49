#pragma once
// report.html (docs/report.md): one self-contained page, no external resource, that shows a design's
// tables (Table 2, Table 4, the chosen generators, the errors), its figures (Fig. 3, 4, 7, 9) and an
// animation of the wing and the generators. Formatting only: every number comes in the ReportInput.
#include <filesystem>
#include <string>

#include "report/report_input.h"

namespace sixbar::report {

std::string render_report(const ReportInput& input);

// Writes render_report(input) to `path` atomically (a temporary file beside it, then a rename); throws
// io::InputError naming the path when it cannot.
void write_report(const std::filesystem::path& path, const ReportInput& input);

}  // namespace sixbar::report

#include "report/report.h"

#include <fstream>
#include <system_error>

#include <unistd.h>

#include "io/input_error.h"
#include "report/animation.h"
#include "report/animation_script.h"
#include "report/figures.h"
#include "report/html.h"
#include "report/tables.h"

namespace sixbar::report {
namespace {

constexpr const char* kStyle = R"CSS(
body { font-family: system-ui, sans-serif; margin: 1.5em auto; padding: 0 1em; max-width: 1240px; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
caption { text-align: left; font-style: italic; padding-bottom: 0.3em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; }
table.numbers td { text-align: right; font-variant-numeric: tabular-nums; }
.dimensions { display: flex; flex-wrap: wrap; gap: 1.2em; }
.absent { color: #8a5a00; background: #fff6e0; border-left: 4px solid #e0a000; padding: 0.4em 0.8em; }
.figure svg { max-width: 100%; height: auto; }
.views { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; text-align: center; }
svg.anim { border: 1px solid #ddd; background: #fff; }
svg.anim .trace { fill: none; stroke: #9bb5d8; stroke-width: 1.2; }
svg.anim .chain { fill: none; stroke: #1f4e8c; stroke-width: 3; stroke-linejoin: round; }
svg.anim .joint { fill: #fff; stroke: #000; stroke-width: 1.2; }
svg.anim .ground { fill: #555; }
svg.anim .crank { fill: none; stroke: #c0392b; stroke-width: 4; }
svg.anim .output { fill: #cfe0f5; stroke: #1f4e8c; stroke-width: 2; }
svg.anim .coupler { fill: #e6e6e6; stroke: #333; stroke-width: 2; }
svg.anim .dyad { fill: none; stroke: #333; stroke-width: 3; }
#report-errors { color: #a00; }
)CSS";

std::string notes(const ReportInput& input) {
  if (input.notes.empty()) return "";
  std::string out = "<ul class=\"notes\">";
  for (const std::string& line : input.notes) out += "<li>" + html_escape(line) + "</li>";
  return out + "</ul>\n";
}

}  // namespace

std::string render_report(const ReportInput& input) {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
                     html_escape(input.title) + "</title>\n<style>" + kStyle + "</style>\n<script>" +
                     kErrorRecorderScript + "</script>\n</head>\n<body>\n<h1>" + html_escape(input.title) +
                     "</h1>\n<ul id=\"report-errors\" hidden></ul>\n" + notes(input);
  page += table2_section(input.table2);
  page += wrist_path_section(input);
  page += joint_functions_section(input);
  page += table4_section(input.table4);
  page += generators_section(input.generators, input.units);
  page += linkages_section(input);
  page += wingtip_path_section(input);
  page += errors_section(input.errors, input.units);
  page += animation_section(input.animation);
  page += more_figures_section(input.more_figures);
  return page + "<script>" + kReadyScript + "</script>\n</body></html>\n";
}

void write_report(const std::filesystem::path& path, const ReportInput& input) {
  const std::string page = render_report(input);
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw io::InputError(path.string() + ": cannot write file");
    out << page;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw io::InputError(path.string() + ": write failed");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw io::InputError(path.string() + ": cannot replace the file: " + error.message());
  }
}

}  // namespace sixbar::report

#include "report/html.h"

#include "io/svg.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace sixbar::report {

std::string html_escape(const std::string& text) { return io::svg_escape(text); }

std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string fixed_or_dash(const std::optional<double>& value, int decimals) {
  return value ? fixed(*value, decimals) : "\u2014";
}

std::string count_or_dash(const std::optional<long>& value) { return value ? std::to_string(*value) : "\u2014"; }

std::string duration_or_dash(const std::optional<double>& seconds) {
  if (!seconds) return "\u2014";
  if (*seconds >= 3600) return fixed(*seconds / 3600, 1) + " h";
  if (*seconds >= 60) return fixed(*seconds / 60, 1) + " min";
  return fixed(*seconds, 1) + " s";
}

std::string degrees(double radians) { return fixed(radians * 180 / std::numbers::pi, 1) + "\u00b0"; }

std::string HtmlTable::str() const {
  std::string out = "<table class=\"" + css_class + "\">";
  if (!caption.empty()) out += "<caption>" + caption + "</caption>";
  out += "<thead><tr>";
  for (const std::string& h : header) out += "<th>" + h + "</th>";
  out += "</tr></thead><tbody>";
  for (const auto& row : rows) {
    out += "<tr>";
    for (std::size_t c = 0; c < row.size(); ++c)  // the first cell names the row
      out += (c == 0 ? "<th>" : "<td>") + row[c] + (c == 0 ? "</th>" : "</td>");
    out += "</tr>";
  }
  return out + "</tbody></table>\n";
}

std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + id + "\"><h2>" + html_escape(title) + "</h2>\n" + body + "</section>\n";
}

std::string absent(const std::string& what) {
  return "<p class=\"absent\">Not available: " + html_escape(what) + "</p>\n";
}

std::string inline_svg(const std::string& svg_document) {
  const std::size_t start = svg_document.find("<svg");
  return "<div class=\"figure\">" + (start == std::string::npos ? svg_document : svg_document.substr(start)) +
         "</div>\n";
}

}  // namespace sixbar::report

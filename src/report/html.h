#pragma once
// Small pieces of HTML for the report: escaping, numbers as text, tables, and the note that a part is absent.
#include <optional>
#include <string>
#include <vector>

namespace sixbar::report {

std::string html_escape(const std::string& text);

// printf-style "%.{decimals}f"; "nan" and "inf" spelled out so that a bad number shows as one.
std::string fixed(double value, int decimals);
// An optional number, or an em dash when it is unknown.
std::string fixed_or_dash(const std::optional<double>& value, int decimals);
std::string count_or_dash(const std::optional<long>& value);
// Seconds as "12.3 s", "4.5 min" or "2.2 h".
std::string duration_or_dash(const std::optional<double>& seconds);
// Radians as degrees with one decimal, "12.3°".
std::string degrees(double radians);

// A table: a header row and body rows of already escaped cell HTML.
struct HtmlTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string css_class = "numbers";

  std::string str() const;
};

// A section: <section id=...><h2>title</h2> body </section>.
std::string section(const std::string& id, const std::string& title, const std::string& body);
// The paragraph that stands for a part of the report that is not available.
std::string absent(const std::string& what);

// An SVG document's text for inlining into HTML (without the XML declaration).
std::string inline_svg(const std::string& svg_document);

}  // namespace sixbar::report

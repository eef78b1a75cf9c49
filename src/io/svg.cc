#include "io/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/input_error.h"
#include "io/output_folder.h"

namespace sixbar::io {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string stroke_attributes(const Stroke& s) {
  std::string out = " stroke=\"" + svg_escape(s.color) + "\" stroke-width=\"" + num(s.width) + "\"";
  if (!s.dash.empty()) out += " stroke-dasharray=\"" + svg_escape(s.dash) + "\"";
  return out;
}

// A "nice" tick spacing for a range: 1, 2 or 5 times a power of ten.
double tick_step(double span, int target_ticks) {
  double raw = span / std::max(1, target_ticks);
  double power = std::pow(10.0, std::floor(std::log10(raw)));
  double scaled = raw / power;
  double nice = scaled < 1.5 ? 1 : scaled < 3.5 ? 2 : scaled < 7.5 ? 5 : 10;
  return nice * power;
}

std::string tick_label(double v, double step) {
  int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step))));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

}  // namespace

std::string svg_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {}

void SvgDocument::line(Point2 a, Point2 b, const Stroke& stroke) {
  elements_.push_back("<line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" +
                      num(b.y) + "\"" + stroke_attributes(stroke) + "/>");
}

void SvgDocument::polyline(const std::vector<Point2>& points, const Stroke& stroke, bool closed) {
  std::string pts;
  for (const auto& p : points) pts += num(p.x) + "," + num(p.y) + " ";
  elements_.push_back(std::string(closed ? "<polygon" : "<polyline") + " points=\"" + pts + "\" fill=\"none\"" +
                      stroke_attributes(stroke) + "/>");
}

void SvgDocument::polygon(const std::vector<Point2>& points, const std::string& fill, const Stroke& stroke) {
  std::string pts;
  for (const auto& p : points) pts += num(p.x) + "," + num(p.y) + " ";
  elements_.push_back("<polygon points=\"" + pts + "\" fill=\"" + svg_escape(fill) + "\"" +
                      stroke_attributes(stroke) + "/>");
}

void SvgDocument::circle(Point2 c, double r, const std::string& fill, const Stroke& stroke) {
  elements_.push_back("<circle cx=\"" + num(c.x) + "\" cy=\"" + num(c.y) + "\" r=\"" + num(r) + "\" fill=\"" +
                      svg_escape(fill) + "\"" + stroke_attributes(stroke) + "/>");
}

void SvgDocument::text(Point2 at, const std::string& content, double size, const std::string& anchor,
                       double rotate_degrees) {
  std::string transform;
  if (rotate_degrees != 0)
    transform = " transform=\"rotate(" + num(rotate_degrees) + " " + num(at.x) + " " + num(at.y) + ")\"";
  elements_.push_back("<text x=\"" + num(at.x) + "\" y=\"" + num(at.y) + "\" font-family=\"sans-serif\" font-size=\"" +
                      num(size) + "\" text-anchor=\"" + svg_escape(anchor) + "\"" + transform + ">" +
                      svg_escape(content) + "</text>");
}

std::string SvgDocument::str() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width_) << "\" height=\"" << num(height_)
      << "\" viewBox=\"0 0 " << num(width_) << " " << num(height_) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const auto& e : elements_) out << e << '\n';
  out << "</svg>\n";
  return out.str();
}

void SvgDocument::save(const std::filesystem::path& path) const {
  const std::string text = str();
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void Chart::draw(SvgDocument& doc, double left, double top, double width, double height) const {
  const double margin_left = 56, margin_right = 12, margin_top = 26, margin_bottom = 40;
  double x0 = left + margin_left, y0 = top + margin_top;
  double w = width - margin_left - margin_right, h = height - margin_top - margin_bottom;

  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& s : series_) {
    for (double v : s.x) xmin = std::min(xmin, v), xmax = std::max(xmax, v);
    for (double v : s.y) ymin = std::min(ymin, v), ymax = std::max(ymax, v);
  }
  if (!std::isfinite(xmin)) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  if (xmax - xmin < 1e-12) xmin -= 0.5, xmax += 0.5;
  if (ymax - ymin < 1e-12) ymin -= 0.5, ymax += 0.5;
  double padx = 0.04 * (xmax - xmin), pady = 0.06 * (ymax - ymin);
  xmin -= padx, xmax += padx, ymin -= pady, ymax += pady;
  double sx = w / (xmax - xmin), sy = h / (ymax - ymin);
  if (equal_aspect) {
    double s = std::min(sx, sy);
    double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
    xmin = cx - 0.5 * w / s, xmax = cx + 0.5 * w / s;
    ymin = cy - 0.5 * h / s, ymax = cy + 0.5 * h / s;
    sx = sy = s;
  }
  auto map = [&](double x, double y) { return Point2{x0 + (x - xmin) * sx, y0 + h - (y - ymin) * sy}; };

  Stroke axis{"#444", 1.0, ""}, grid{"#ddd", 0.6, ""};
  double xs = tick_step(xmax - xmin, 6), ys = tick_step(ymax - ymin, 5);
  for (double t = std::ceil(xmin / xs) * xs; t <= xmax; t += xs) {
    doc.line(map(t, ymin), map(t, ymax), grid);
    doc.text({map(t, ymin).x, y0 + h + 14}, tick_label(t, xs), 10, "middle");
  }
  for (double t = std::ceil(ymin / ys) * ys; t <= ymax; t += ys) {
    doc.line(map(xmin, t), map(xmax, t), grid);
    doc.text({x0 - 4, map(xmin, t).y + 3}, tick_label(t, ys), 10, "end");
  }
  doc.polyline({{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}}, axis, true);
  if (!title.empty()) doc.text({x0 + w / 2, top + 16}, title, 13, "middle");
  if (!x_label.empty()) doc.text({x0 + w / 2, y0 + h + 32}, x_label, 11, "middle");
  if (!y_label.empty()) doc.text({left + 14, y0 + h / 2}, y_label, 11, "middle", -90);

  double legend_y = y0 + 12;
  for (const auto& s : series_) {
    std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.as_points) {
      for (std::size_t i = 0; i < n; ++i) doc.circle(map(s.x[i], s.y[i]), s.marker_radius, s.stroke.color, {"none", 0, ""});
    } else {
      std::vector<Point2> pts;
      pts.reserve(n);
      for (std::size_t i = 0; i < n; ++i) pts.push_back(map(s.x[i], s.y[i]));
      doc.polyline(pts, s.stroke);
    }
    if (!s.label.empty()) {
      doc.line({x0 + w - 110, legend_y - 4}, {x0 + w - 92, legend_y - 4}, {s.stroke.color, 2.0, s.stroke.dash});
      doc.text({x0 + w - 88, legend_y}, s.label, 10);
      legend_y += 14;
    }
  }
}

}  // namespace sixbar::io

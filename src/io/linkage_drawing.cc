#include "io/linkage_drawing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sixbar::io {

namespace {

struct Frame {
  double scale, x0, y0, left, top, height;
  Point2 operator()(Point2 p) const { return {left + (p.x - x0) * scale, top + height - (p.y - y0) * scale}; }
};

void ground_pivot(SvgDocument& doc, Point2 at, double size) {
  const Stroke thin{"black", 1.0, ""};
  doc.polygon({{at.x, at.y}, {at.x - size, at.y + 1.6 * size}, {at.x + size, at.y + 1.6 * size}}, "white",
              Stroke{"black", 1.5, ""});
  const double base = at.y + 1.6 * size;
  doc.line({at.x - 1.5 * size, base}, {at.x + 1.5 * size, base}, Stroke{"black", 1.5, ""});
  for (int k = 0; k < 6; ++k) {
    const double x = at.x - 1.5 * size + k * 0.6 * size;
    doc.line({x, base + 0.6 * size}, {x + 0.6 * size, base}, thin);  // hatching
  }
}

}  // namespace

void draw_linkage(SvgDocument& doc, const LinkageSketch& s, double left, double top, double width, double height) {
  const Point2 points[] = {s.A, s.B, s.C, s.D, s.F, s.G, s.H};
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const Point2& p : points) {
    x_min = std::min(x_min, p.x);
    x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
  }
  const double margin = 0.12 * std::max({x_max - x_min, y_max - y_min, 1e-9});
  x_min -= margin;
  x_max += margin;
  y_min -= 2 * margin;  // room for the ground symbols
  y_max += margin;
  const double title_space = s.title.empty() ? 0 : 24;
  const double scale = std::min(width / (x_max - x_min), (height - title_space) / (y_max - y_min));
  const double used_w = scale * (x_max - x_min), used_h = scale * (y_max - y_min);
  const Frame f{scale, x_min, y_min, left + 0.5 * (width - used_w), top + title_space + 0.5 * (height - title_space - used_h),
                used_h};
  if (!s.title.empty()) doc.text({left + width / 2, top + 16}, s.title, 14, "middle");

  const double pin = 5;
  // Ternary links as shaded triangles: the output BDF and the coupler CGH.
  doc.polygon({f(s.B), f(s.D), f(s.F)}, "#cfe0f5", Stroke{"#1f4e8c", 2.5, ""});
  doc.polygon({f(s.C), f(s.G), f(s.H)}, "#e6e6e6", Stroke{"#333333", 2.5, ""});
  // Binary links DG and FH.
  doc.line(f(s.D), f(s.G), Stroke{"#333333", 3.5, ""});
  doc.line(f(s.F), f(s.H), Stroke{"#333333", 3.5, ""});
  // The input crank AC, marked in red with an arrow of rotation about A.
  doc.line(f(s.A), f(s.C), Stroke{"#c0392b", 5, ""});
  const Point2 a = f(s.A);
  const double r = 0.45 * std::hypot(f(s.C).x - a.x, f(s.C).y - a.y);
  const double start = std::atan2(-(f(s.C).y - a.y), f(s.C).x - a.x);
  std::vector<Point2> arc;
  for (int k = 0; k <= 12; ++k) {
    const double t = start + 0.9 * k / 12.0;
    arc.push_back({a.x + r * std::cos(t), a.y - r * std::sin(t)});
  }
  doc.polyline(arc, Stroke{"#c0392b", 1.5, ""});
  const double tip = start + 0.9;
  const Point2 end = arc.back();
  const Point2 dir{-std::sin(tip), -std::cos(tip)};  // tangent of the arc on screen
  const Point2 nrm{std::cos(tip), -std::sin(tip)};
  doc.polygon({{end.x + 7 * dir.x, end.y + 7 * dir.y}, {end.x + 3 * nrm.x, end.y + 3 * nrm.y},
               {end.x - 3 * nrm.x, end.y - 3 * nrm.y}},
              "#c0392b", Stroke{"#c0392b", 1, ""});
  // Ground pivots and joints.
  ground_pivot(doc, f(s.A), 7);
  ground_pivot(doc, f(s.B), 7);
  const struct {
    Point2 p;
    const char* name;
  } joints[] = {{s.A, "A"}, {s.B, "B"}, {s.C, "C"}, {s.D, "D"}, {s.F, "F"}, {s.G, "G"}, {s.H, "H"}};
  for (const auto& j : joints) {
    doc.circle(f(j.p), pin, "white", Stroke{"black", 1.5, ""});
    doc.text({f(j.p).x + 8, f(j.p).y - 8}, j.name, 13);
  }
  doc.text({a.x - 10, a.y + 40}, "input", 11, "end");
  doc.text({f(s.B).x + 12, f(s.B).y + 24}, "output", 11, "start");
}

SvgDocument linkage_svg(const LinkageSketch& sketch, double width, double height) {
  SvgDocument doc(width, height);
  draw_linkage(doc, sketch, 10, 10, width - 20, height - 20);
  return doc;
}

SvgDocument input_output_svg(const InputOutputCurves& curves, double width, double height) {
  constexpr double deg = 180 / std::numbers::pi;
  Chart chart;
  chart.title = curves.title;
  chart.x_label = "crank angle phi (deg)";
  chart.y_label = "output angle psi (deg)";
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  if (!curves.target.empty()) {
    ChartSeries target;
    target.label = "target function";
    target.stroke = Stroke{"#9a9a9a", 3.5, ""};
    for (const Point2& p : curves.target) {
      target.x.push_back(p.x * deg);
      target.y.push_back(p.y * deg);
    }
    chart.add(target);
  }
  int index = 0;
  for (const auto& branch : curves.branches) {
    ChartSeries piece;
    piece.stroke = Stroke{colors[index % 7], 1.8, ""};
    piece.label = "branch " + std::to_string(index + 1);
    double previous = -1;
    for (const Point2& p : branch) {
      double x = std::fmod(p.x * deg, 360.0);
      if (x < 0) x += 360;
      if (previous >= 0 && std::abs(x - previous) > 180 && piece.x.size() > 1) {
        chart.add(piece);
        piece.x.clear();
        piece.y.clear();
        piece.label.clear();
      }
      piece.x.push_back(x);
      piece.y.push_back(p.y * deg);
      previous = x;
    }
    if (!piece.x.empty()) chart.add(piece);
    ++index;
  }
  if (!curves.task_points.empty()) {
    ChartSeries tasks;
    tasks.label = "task positions";
    tasks.as_points = true;
    tasks.marker_radius = 4;
    tasks.stroke = Stroke{"#d62728", 1.5, ""};
    for (const Point2& p : curves.task_points) {
      double x = std::fmod(p.x * deg, 360.0);
      if (x < 0) x += 360;
      tasks.x.push_back(x);
      tasks.y.push_back(p.y * deg);
    }
    chart.add(tasks);
  }
  SvgDocument doc(width, height);
  chart.draw(doc, 0, 0, width, height);
  return doc;
}

}  // namespace sixbar::io

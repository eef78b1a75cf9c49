#pragma once
// A small SVG writer: a document of primitives, and a chart (axes, ticks, series, legend) drawn into a
// rectangle of it. Data coordinates are mapped by the chart; the document works in pixels.
#include <filesystem>
#include <string>
#include <vector>

namespace sixbar::io {

struct Point2 {
  double x = 0, y = 0;
};

struct Stroke {
  std::string color = "black";
  double width = 1.0;
  std::string dash;  // SVG stroke-dasharray, empty for solid
};

class SvgDocument {
 public:
  SvgDocument(double width, double height);

  void line(Point2 a, Point2 b, const Stroke& stroke);
  void polyline(const std::vector<Point2>& points, const Stroke& stroke, bool closed = false);
  void circle(Point2 center, double radius, const std::string& fill, const Stroke& stroke);
  void polygon(const std::vector<Point2>& points, const std::string& fill, const Stroke& stroke);
  // anchor: "start", "middle" or "end".
  void text(Point2 at, const std::string& content, double size = 12, const std::string& anchor = "start",
            double rotate_degrees = 0);

  std::string str() const;
  // Throws io::InputError when the file cannot be written.
  void save(const std::filesystem::path& path) const;

 private:
  double width_, height_;
  std::vector<std::string> elements_;
};

struct ChartSeries {
  std::vector<double> x, y;
  std::string label;
  Stroke stroke;
  bool as_points = false;  // markers instead of a polyline
  double marker_radius = 2.5;
};

// A 2-D chart. With equal_aspect the two axes use one scale (for geometry: paths, linkages).
class Chart {
 public:
  std::string title, x_label, y_label;
  bool equal_aspect = false;

  void add(ChartSeries series) { series_.push_back(std::move(series)); }
  // Draws into the rectangle [left, left + width] x [top, top + height] of the document.
  void draw(SvgDocument& doc, double left, double top, double width, double height) const;

 private:
  std::vector<ChartSeries> series_;
};

// Escapes &, <, > and quotes for SVG text content and attributes.
std::string svg_escape(const std::string& text);

}  // namespace sixbar::io

#include "io/device_dimensions_file.h"

#include <cstdio>
#include <fstream>

#include "io/input_error.h"

namespace sixbar::io {

namespace {

std::string letter(trajectory::Joint j) { return std::string(1, trajectory::joint_letter(j)); }

void save_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot write file");
  out << text;
  if (!out) throw InputError(path.string() + ": write failed");
}

}  // namespace

Json dimension_table_to_json(const device::DimensionTable& table) {
  Json generators = Json::object();
  for (const device::GeneratorDimensions& g : table.generators) {
    Json links = Json::object(), pivots = Json::object();
    for (const auto& l : g.links) links[l.name] = l.length;
    for (const auto& p : g.pivots) pivots[std::string(1, p.name)] = Json::array({p.x, p.y});
    generators[letter(g.joint)] = Json{
        {"scale", g.scale},
        {"layer", g.layer},
        {"layer_z", g.layer_z},
        {"placement_angle", g.placement_angle},
        {"transmission", {{"kind", device::transmission_name(g.transmission.kind)},
                          {"ratio", g.transmission.ratio},
                          {"sign", g.transmission.sign}}},
        {"links", links},
        {"pivots", pivots},
        {"transmission_angle", {{"min", g.transmission_min}, {"max", g.transmission_max},
                                {"worst", g.transmission_worst}, {"worst_theta", g.transmission_worst_theta},
                                {"unit", "rad"}}},
        {"footprint", {{"width", g.footprint_width}, {"height", g.footprint_height}}}};
  }
  return Json{{"generators", generators}};
}

void write_dimensions_json(const std::filesystem::path& path, const device::DimensionTable& table) {
  save_json_file(path, dimension_table_to_json(table));
}

void write_links_csv(const std::filesystem::path& path, const device::DimensionTable& table) {
  std::string text = "joint,link,length\n";
  char line[96];
  for (const auto& g : table.generators)
    for (const auto& l : g.links) {
      std::snprintf(line, sizeof line, "%c,%s,%.12g\n", trajectory::joint_letter(g.joint), l.name.c_str(), l.length);
      text += line;
    }
  save_text(path, text);
}

void write_pivots_csv(const std::filesystem::path& path, const device::DimensionTable& table) {
  std::string text = "joint,pivot,x,y\n";
  char line[96];
  for (const auto& g : table.generators)
    for (const auto& p : g.pivots) {
      std::snprintf(line, sizeof line, "%c,%c,%.12g,%.12g\n", trajectory::joint_letter(g.joint), p.name, p.x, p.y);
      text += line;
    }
  save_text(path, text);
}

DxfDrawing outline_drawing(const std::vector<device::LinkOutline>& outlines) {
  DxfDrawing d;
  for (const device::LinkOutline& link : outlines) {
    d.layers.push_back(link.layer);
    for (const auto& l : link.lines) d.lines.push_back({link.layer, l.x1, l.y1, l.x2, l.y2});
    for (const auto& a : link.arcs) d.arcs.push_back({link.layer, a.cx, a.cy, a.radius, a.start_degrees, a.end_degrees});
    for (const auto& c : link.holes) d.circles.push_back({link.layer, c.cx, c.cy, c.radius});
  }
  return d;
}

}  // namespace sixbar::io

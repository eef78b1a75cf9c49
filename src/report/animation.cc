#include "report/animation.h"

#include <cmath>
#include <array>
#include <cstdio>
#include <vector>

#include "report/animation_script.h"
#include "report/html.h"

namespace sixbar::report {
namespace {

// Numbers for the page's JSON: 6 significant digits, and 0 for what JSON cannot hold. Built by appends
// (GCC 12 warns falsely, -Wrestrict, on chains of string + temporary).
void append_number(std::string& out, double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", std::isfinite(v) ? v : 0.0);
  out += buffer;
}

void append_point(std::string& out, const Point3& p) {
  out += '[';
  for (std::size_t c = 0; c < 3; ++c) {
    if (c) out += ',';
    append_number(out, p[c]);
  }
  out += ']';
}

void append_point(std::string& out, const Point2& p) {
  out += '[';
  append_number(out, p.x);
  out += ',';
  append_number(out, p.y);
  out += ']';
}

template <class Items, class Append>
void append_list(std::string& out, const Items& items, Append append) {
  out += '[';
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += ',';
    first = false;
    append(out, item);
  }
  out += ']';
}

}  // namespace

std::string animation_json(const Animation& a, std::string* dropped) {
  const std::size_t n = a.crank_angle.size();
  std::string out = "{\"theta\":";
  append_list(out, a.crank_angle, append_number);
  const bool chain = a.chain.size() == n;
  if (!chain && !a.chain.empty() && dropped) *dropped += "the wing (its frame count differs from the crank angles'); ";
  out += ",\"chain\":";
  append_list(out, chain ? a.chain : std::vector<ChainFrame>{}, [](std::string& o, const ChainFrame& f) {
    append_list(o, std::array<Point3, 4>{f.shoulder, f.elbow, f.wrist, f.wingtip},
                [](std::string& p, const Point3& q) { append_point(p, q); });
  });
  std::vector<const GeneratorAnimation*> kept;
  for (const GeneratorAnimation& g : a.generators) {
    if (g.frames.size() == n) {
      kept.push_back(&g);
    } else if (dropped) {
      *dropped += "generator ";
      *dropped += trajectory::joint_letter(g.joint);
      *dropped += " (its frame count differs); ";
    }
  }
  out += ",\"generators\":";
  append_list(out, kept, [](std::string& o, const GeneratorAnimation* g) {
    o += "{\"joint\":\"";
    o += trajectory::joint_letter(g->joint);
    o += "\",\"frames\":";
    append_list(o, g->frames, [](std::string& p, const GeneratorFrame& f) {
      append_list(p, f.joints, [](std::string& q, const Point2& z) { append_point(q, z); });
    });
    o += '}';
  });
  return out + "}";
}

std::string animation_section(const std::optional<Animation>& animation) {
  const std::string title = "Animation: the wing and the generators over one crank turn";
  if (!animation || animation->crank_angle.empty())
    return section("animation", title, absent("no animation frames (run the device stage)"));
  std::string dropped;
  const std::string json = animation_json(*animation, &dropped);
  std::string body =
      "<div class=\"controls\"><button id=\"frame-play\" type=\"button\">pause</button> "
      "<input id=\"frame-slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"frame\"> "
      "<span id=\"frame-label\"></span></div>\n";
  if (!dropped.empty()) body += absent("left out of the animation: " + dropped);
  if (animation->chain.size() == animation->crank_angle.size()) {
    body += "<div class=\"views\">";
    const char* views[][2] = {{"lateral", "y \u2192, z \u2191"}, {"cephalad", "x \u2192, z \u2191"},
                              {"dorsal", "x \u2192, y \u2191"}};
    for (const auto& view : views) {
      body += "<figure><svg id=\"wing-";
      body += view[0];
      body += "\" class=\"anim\" viewBox=\"0 0 320 320\" width=\"320\" height=\"320\"></svg><figcaption>";
      body += view[0];
      body += " view (";
      body += view[1];
      body += "); the wingtip's path in light blue</figcaption></figure>";
    }
    body += "</div>\n";
  } else {
    body += absent("the wing's frames");
  }
  body += "<div class=\"views\">";
  for (const GeneratorAnimation& g : animation->generators) {
    const char letter = trajectory::joint_letter(g.joint);
    body += std::string("<figure><svg id=\"generator-") + letter +
            "\" class=\"anim\" viewBox=\"0 0 240 240\" width=\"240\" height=\"240\"></svg><figcaption>generator of "
            "\u03c8<sub>" + letter + "</sub></figcaption></figure>";
  }
  body += "</div>\n";
  if (animation->generators.empty()) body += absent("the generators' frames");
  // "</" cannot occur in the numbers; the JSON is safe inside <script>.
  body += "<script type=\"application/json\" id=\"animation-data\">" + json + "</script>\n<script>" +
          kAnimationScript + "</script>\n";
  return section("animation", title, body);
}

}  // namespace sixbar::report

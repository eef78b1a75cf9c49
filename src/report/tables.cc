#include "report/tables.h"

#include <algorithm>
#include <array>
#include <functional>

#include "report/html.h"

namespace sixbar::report {
namespace {

using trajectory::Joint;

std::string psi(Joint j) { return std::string("\u03c8<sub>") + trajectory::joint_letter(j) + "</sub>"; }

// Coefficient `row` of a series: 0 the constant, 1..o the a_m, o+1..2o the b_m of the common order o.
std::string coefficient(const std::optional<trajectory::FourierSeries>& f, bool cosine, int m) {
  if (!f) return "\u2014";
  if (m == 0) return fixed(f->constant(), 6);
  if (m > f->order()) return "";
  return fixed((cosine ? f->a() : f->b())[static_cast<std::size_t>(m - 1)], 6);
}

int largest_order(const CoefficientTable& t) {
  int order = 0;
  for (const auto* side : {&t.fitted, &t.paper})
    for (const auto& f : *side)
      if (f) order = std::max(order, f->order());
  return order;
}

std::string point(Point2 p, int decimals) {
  std::string out = "(";  // by appends: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary
  out += fixed(p.x, decimals);
  out += ", ";
  out += fixed(p.y, decimals);
  out += ")";
  return out;
}

}  // namespace

std::string table2_section(const std::optional<CoefficientTable>& table) {
  const std::string title = "Table 2: Fourier coefficients of the joint functions";
  if (!table) return section("table2", title, absent("no fitted joint functions (run the fit stage)"));
  HtmlTable t;
  t.caption = "f(\u03c6) = c + \u03a3 a<sub>m</sub> cos m\u03c6 + b<sub>m</sub> sin m\u03c6, radians; "
              "sixbar's fit beside the paper's printed values";
  t.header.push_back("");
  for (Joint j : trajectory::kJoints) {
    t.header.push_back(psi(j) + " sixbar");
    t.header.push_back(psi(j) + " paper");
  }
  const int order = largest_order(*table);
  auto add_row = [&](const std::string& name, bool cosine, int m) {
    std::vector<std::string> row{name};
    for (std::size_t j = 0; j < 4; ++j) {
      row.push_back(coefficient(table->fitted[j], cosine, m));
      row.push_back(coefficient(table->paper[j], cosine, m));
    }
    t.rows.push_back(std::move(row));
  };
  add_row("c (a<sub>0</sub>)", true, 0);
  for (int m = 1; m <= order; ++m) add_row("a<sub>" + std::to_string(m) + "</sub>", true, m);
  for (int m = 1; m <= order; ++m) add_row("b<sub>" + std::to_string(m) + "</sub>", false, m);
  return section("table2", title, t.str());
}

std::string table4_section(const std::optional<CountsTable>& table) {
  const std::string title = "Table 4: solutions and computation times";
  if (!table) return section("table4", title, absent("no synthesis or analysis counts (run the candidates stage)"));
  HtmlTable t;
  t.caption = "per joint, sixbar's counts beside the paper's";
  t.header.push_back("");
  for (Joint j : trajectory::kJoints) {
    t.header.push_back(psi(j) + " sixbar");
    t.header.push_back(psi(j) + " paper");
  }
  using Cell = std::function<std::string(const JointCounts&)>;
  auto add_row = [&](const std::string& name, const Cell& cell) {
    std::vector<std::string> row{name};
    for (std::size_t j = 0; j < 4; ++j) {
      row.push_back(table->sixbar[j] ? cell(*table->sixbar[j]) : "\u2014");
      row.push_back(table->paper[j] ? cell(*table->paper[j]) : "\u2014");
    }
    t.rows.push_back(std::move(row));
  };
  add_row("linkage solutions", [](const JointCounts& c) { return count_or_dash(c.linkage_solutions); });
  add_row("design candidates", [](const JointCounts& c) { return count_or_dash(c.design_candidates); });
  for (std::size_t p = 0; p < 6; ++p)
    add_row("reaching " + std::to_string(11 - p) + " points",
            [p](const JointCounts& c) { return count_or_dash(c.reaching_points[p]); });
  add_row("fully rotating crank", [](const JointCounts& c) { return count_or_dash(c.fully_rotating); });
  add_row("synthesis time", [](const JointCounts& c) { return duration_or_dash(c.synthesis_seconds); });
  add_row("analysis time", [](const JointCounts& c) { return duration_or_dash(c.analysis_seconds); });
  return section("table4", title, t.str());
}

std::string generators_section(const std::vector<Generator>& generators, const std::string& units) {
  const std::string title = "The chosen function generators";
  if (generators.empty())
    return section("generators", title, absent("no generator chosen yet (run the candidates stage)"));
  HtmlTable summary;
  summary.caption = "each linkage in its own frame (A = 0, B = 1), in its initial configuration";
  summary.header.push_back("");
  for (const Generator& g : generators) summary.header.push_back(psi(g.joint));
  using Cell = std::function<std::string(const Generator&)>;
  auto add_row = [&](const std::string& name, const Cell& cell) {
    std::vector<std::string> row{name};
    for (const Generator& g : generators) row.push_back(cell(g));
    summary.rows.push_back(std::move(row));
  };
  const char* names[] = {"C", "D", "F", "G", "H"};
  for (std::size_t p = 0; p < 5; ++p)
    add_row(names[p], [p](const Generator& g) { return point(g.linkage[p], 4); });
  add_row("\u03c6<sub>start</sub>", [](const Generator& g) { return fixed(g.phi_start, 4); });
  add_row("\u03c8<sub>start</sub>", [](const Generator& g) { return fixed(g.psi_start, 4); });
  add_row("k (task points in order)", [](const Generator& g) { return std::to_string(g.k); });
  const bool refined = std::any_of(generators.begin(), generators.end(),
                                   [](const Generator& g) { return g.synthesized_structural_error.has_value(); });
  if (refined) {
    add_row("structural error as synthesized (rad)", [](const Generator& g) {
      return fixed_or_dash(g.synthesized_structural_error ? g.synthesized_structural_error : g.structural_error, 5);
    });
    add_row("refined: points meeting f", [](const Generator& g) {
      return g.refined_meets ? std::to_string(*g.refined_meets) : std::string("\u2014 (not refined)");
    });
  }
  add_row(refined ? "structural error, built (rad)" : "structural error (rad)",
          [](const Generator& g) { return fixed_or_dash(g.structural_error, 5); });
  add_row("transmission angle", [](const Generator& g) {
    return degrees(g.transmission_min) + " \u2013 " + degrees(g.transmission_max);
  });
  std::string body = summary.str() + "<div class=\"dimensions\">";
  for (const Generator& g : generators) {
    HtmlTable dims;
    dims.caption = psi(g.joint) + ": dimensions (" + html_escape(units) + ")";
    dims.header = {"", "value"};
    for (const NamedLength& l : g.link_lengths) dims.rows.push_back({html_escape(l.name), fixed(l.length, 4)});
    for (const NamedPoint& p : g.joints) dims.rows.push_back({html_escape(p.name), point(p.at, 4)});
    if (dims.rows.empty()) dims.rows.push_back({"dimensions", "\u2014"});
    body += dims.str();
  }
  return section("generators", title, body + "</div>\n");
}

std::string errors_section(const std::optional<ErrorTable>& errors, const std::string& units) {
  const std::string title = "Errors";
  if (!errors) return section("errors", title, absent("no generated motion to compare (run the device stage)"));
  std::string body;
  HtmlTable joints;
  joints.caption = "|\u03c8 \u2212 f| over the crank turn, the generator's joint angle against its target function";
  joints.header = {"joint", "max (rad)", "RMS (rad)"};
  for (const JointError& e : errors->joints)
    joints.rows.push_back({psi(e.joint), fixed(e.max_abs, 5), fixed(e.rms, 5)});
  body += errors->joints.empty() ? absent("no per-joint errors") : joints.str();
  body += "<p>wrist path: max " + fixed_or_dash(errors->wrist_max, 4) + " " + html_escape(units) + ", RMS " +
          fixed_or_dash(errors->wrist_rms, 4) + " " + html_escape(units) + "</p>\n";
  const std::size_t points = std::max(errors->wrist_distances.size(), errors->wingtip_distances.size());
  if (points == 0) return section("errors", title, body + absent("no per-point distances"));
  HtmlTable per_point;
  per_point.caption = "distance of the generated chain from the target points (" + html_escape(units) + ")";
  per_point.header = {"i", "wrist to W<sub>i</sub>", "wingtip to V<sub>i</sub>"};
  for (std::size_t i = 0; i < points; ++i) {
    auto at = [i](const std::vector<double>& d) { return i < d.size() ? fixed(d[i], 3) : std::string("\u2014"); };
    per_point.rows.push_back({std::to_string(i + 1), at(errors->wrist_distances), at(errors->wingtip_distances)});
  }
  return section("errors", title, body + per_point.str());
}

}  // namespace sixbar::report

#include "device/dimension_table.h"

#include <stdexcept>

namespace sixbar::device {

const PivotPosition& GeneratorDimensions::pivot(char name) const {
  for (const PivotPosition& p : pivots)
    if (p.name == name) return p;
  throw std::out_of_range(std::string("no pivot ") + name);
}

mechanism::PlacedLinkage placed_joints(const GeneratorUnit& unit) {
  return mechanism::place(unit.linkage, unit.world());
}

DimensionTable dimension_table(const Device& device, const std::array<GeneratorCheck, 4>& checks) {
  DimensionTable table;
  for (Joint j : trajectory::kJoints) {
    const GeneratorUnit& unit = device[j];
    GeneratorDimensions& g = table.generators[static_cast<std::size_t>(j)];
    g.joint = j;
    g.scale = unit.scale;
    g.layer = unit.placement.layer;
    g.layer_z = unit.placement.layer * device.crank.layer_pitch;
    g.placement_angle = unit.placement.angle;
    g.transmission = unit.transmission;
    const mechanism::LinkLengths l = mechanism::link_lengths(unit.linkage);
    const double s = unit.scale;  // lengths scale with |AB| (paper §9)
    g.links = {{"AB", s * l.ground_AB},  {"AC", s * l.crank_AC},   {"BD", s * l.output_BD}, {"BF", s * l.output_BF},
               {"DF", s * l.output_DF},  {"CG", s * l.coupler_CG}, {"CH", s * l.coupler_CH}, {"GH", s * l.coupler_GH},
               {"DG", s * l.dyad_DG},    {"FH", s * l.dyad_FH}};
    const mechanism::PlacedLinkage p = placed_joints(unit);
    for (const auto& [name, z] : {std::pair{'A', p.A}, std::pair{'B', p.B}, std::pair{'C', p.C}, std::pair{'D', p.D},
                                  std::pair{'F', p.F}, std::pair{'G', p.G}, std::pair{'H', p.H}})
      g.pivots.push_back({name, z.real(), z.imag()});
    const GeneratorCheck& c = checks[static_cast<std::size_t>(j)];
    g.transmission_min = c.transmission_min;
    g.transmission_max = c.transmission_max;
    g.transmission_worst = c.transmission_worst;
    g.transmission_worst_theta = c.transmission_worst_theta;
    g.footprint_width = s * c.footprint_width;
    g.footprint_height = s * c.footprint_height;
  }
  return table;
}

}  // namespace sixbar::device

#pragma once
// The dimension tables of a packaged device: for each generator every link length and pivot position in
// the motion's units (inches for the magpie), in its layer's plane with the shaft at the origin and the
// linkage in its assembly configuration, and its transmission-angle range over the crank turn. What a
// shop needs to build it; io writes it as CSV and JSON, and the DXF outlines use the same numbers.
#include <array>
#include <string>
#include <vector>

#include "device/device.h"
#include "device/packaging.h"

namespace sixbar::device {

struct LinkDimension {
  std::string name;  // "AB" (ground), "AC" (crank), "BD", "BF", "DF" (output BDF), "CG", "CH", "GH"
                     // (coupler CGH), "DG", "FH" (dyads)
  double length = 0;
};

struct PivotPosition {
  char name = 'A';  // A, B (ground), C, D, F, G, H
  double x = 0, y = 0;
};

struct GeneratorDimensions {
  Joint joint = Joint::A;
  double scale = 1;  // |AB|
  int layer = 0;
  double layer_z = 0;         // position along the shaft
  double placement_angle = 0;  // direction of A->B, radians
  Transmission transmission;
  std::vector<LinkDimension> links;    // the 10 above, in that order
  std::vector<PivotPosition> pivots;   // A, B, C, D, F, G, H
  double transmission_min = 0, transmission_max = 0;  // radians, over mu_G and mu_H on the turn
  double transmission_worst = 0;        // min over the turn of min(mu, pi - mu), radians
  double transmission_worst_theta = 0;  // the machine crank angle where it occurs
  double footprint_width = 0, footprint_height = 0;  // swept bounding box, motion's units

  const PivotPosition& pivot(char name) const;
};

struct DimensionTable {
  std::array<GeneratorDimensions, 4> generators;  // indexed by Joint
};

// The joints of a generator placed in its layer (initial configuration, motion's units).
mechanism::PlacedLinkage placed_joints(const GeneratorUnit& unit);

DimensionTable dimension_table(const Device& device, const std::array<GeneratorCheck, 4>& checks);

}  // namespace sixbar::device

#pragma once
// The device of the paper's §9 (Fig. 8): a TRR chain whose four joints are each moved by a Stephenson II
// function generator, all four on one crank shaft. This header is the typed model; packaging.h builds one
// from chosen generators, simulation.h turns its crank, docs/device.md describes it and its file.
#include <array>
#include <optional>
#include <string>

#include "kinematics/trr_chain.h"
#include "mechanism/linkage.h"
#include "trajectory/fourier_series.h"
#include "trajectory/joint_functions.h"
#include "trajectory/motion.h"

namespace sixbar::device {

using mechanism::Complex;
using trajectory::Joint;

// How a generator's output link drives its chain joint (paper §9: psi_A through bevel gears, psi_B
// directly, psi_C and psi_D through pulleys).
enum class TransmissionKind { kDirect, kBevel, kPulley };

const char* transmission_name(TransmissionKind kind);  // "direct", "bevel", "pulley"
std::optional<TransmissionKind> transmission_from_name(const std::string& name);

// joint angle = psi_start + sign * ratio * psi, psi the output link's rotation from its initial
// configuration. The sign is +1 when the gears mesh (the belt runs) so that the joint turns with the
// output link; -1 would be a crossed belt or the other bevel side.
struct Transmission {
  TransmissionKind kind = TransmissionKind::kDirect;
  double ratio = 1;
  int sign = 1;
};

// Where a generator sits: its ground pivot A on the common crank shaft (the z-axis of the device), the
// angle of A->B about the shaft, and its layer along the shaft (layer * Crank::layer_pitch).
struct GeneratorPlacement {
  double angle = 0;  // radians, direction of A->B in the layer's plane
  int layer = 0;
};

// A configuration (phi, psi) of the linkage on its own axes; the assembly branch is the working branch
// through it. The generator file's initial configuration is (0, 0) (docs/generator-file.md).
struct AssemblyConfiguration {
  double phi = 0, psi = 0;
};

// One joint's generator in the device. Machine crank angle theta turns the linkage's crank to
// phi = theta - phi_start (docs/generator-file.md), and the joint angle is psi_start + sign ratio psi(phi).
struct GeneratorUnit {
  Joint joint = Joint::A;
  mechanism::Linkage linkage;  // in its own frame, A = 0, B = 1, initial configuration
  double phi_start = 0, psi_start = 0;
  AssemblyConfiguration assembly;
  double scale = 1;  // |AB| in the motion's units (inches for the magpie)
  GeneratorPlacement placement;
  Transmission transmission;
  trajectory::FourierSeries target;  // the joint function it was chosen for, f(theta)

  // The similarity from the linkage's frame (A = 0, B = 1) to the layer's plane, shaft at the origin.
  mechanism::Placement world() const;
};

struct Crank {
  double layer_pitch = 0;  // spacing of the layers along the shaft, motion's units
};

struct Device {
  trajectory::Motion motion;  // the chain and the target it was built for
  Crank crank;
  std::array<GeneratorUnit, 4> generators;  // indexed by Joint: generators[0] drives A, ...

  const kinematics::TrrChain& chain() const { return motion.chain; }
  const GeneratorUnit& operator[](Joint j) const { return generators[static_cast<std::size_t>(j)]; }
  GeneratorUnit& operator[](Joint j) { return generators[static_cast<std::size_t>(j)]; }
};

// Why a device is inconsistent: `item` names the offending part in device.json's terms
// ("generators.B.scale"), `what` says what is wrong.
struct DeviceIssue {
  std::string item, what;
};

// Bounds that keep a hostile file from stalling the crank-angle arithmetic (an angle of 1e300 rad does
// not move by a step) or overflowing the drawings.
inline constexpr double kMaxDeviceAngle = 1e4;    // |phi_start|, |psi_start|, assembly, placement angle (rad)
inline constexpr double kMaxDeviceLength = 1e9;   // scale, layer pitch (motion's units)
inline constexpr double kMaxTransmissionRatio = 1e3;

// The first inconsistency of the device, or nothing: a generator in the wrong slot, a scale that is not
// in (0, kMaxDeviceLength], a transmission ratio outside (0, kMaxTransmissionRatio] or a sign other than
// +-1, an angle beyond kMaxDeviceAngle, two generators on one layer, a degenerate linkage, an assembly
// configuration the linkage cannot take, a non-positive chain length.
std::optional<DeviceIssue> validate(const Device& device);

}  // namespace sixbar::device

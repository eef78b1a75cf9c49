#pragma once
// The device file (`device.json`, docs/device.md): a packaged device -- the motion it was built for, the
// crank, and per joint its generator, scale, placement, transmission and target function. Reading parses,
// refuses unknown keys, missing keys and non-finite numbers, checks the device's consistency
// (device::validate), and throws InputError("FILE: ITEM: what is wrong") before any long work. That every
// generator's target is the motion's own fitted joint function is check_targets' to say, once the caller
// has fitted the motion (io does no numerics).
#include <filesystem>
#include <string>

#include "device/device.h"
#include "io/json_file.h"
#include "trajectory/joint_functions.h"

namespace sixbar::io {

inline constexpr const char* kDeviceFormat = "sixbar-device/1";

// How the device was packaged (informational: the simulation does not repeat the checks).
struct PackagingRecord {
  double envelope = 0;          // motion's units
  double min_transmission = 0;  // radians
};

struct DeviceFile {
  device::Device device;
  PackagingRecord packaging;
};

// A generator's target matches the motion's f_j when they differ by at most this anywhere (radians).
inline constexpr double kTargetTolerance = 1e-6;

DeviceFile parse_device(const Json& json, const std::string& origin);
DeviceFile read_device_file(const std::filesystem::path& path);

Json device_to_json(const device::Device& device, const PackagingRecord& packaging);
void write_device_file(const std::filesystem::path& path, const device::Device& device,
                       const PackagingRecord& packaging);

// Throws InputError("ORIGIN: generators.J.target: differs from the motion's f_J ...") for the first
// generator whose target is farther than kTargetTolerance from `functions` (the motion's fitted ones).
void check_targets(const device::Device& device, const trajectory::JointFunctions& functions, const std::string& origin);

// The largest |f(theta) - g(theta)| over 256 crank angles of a turn.
double function_distance(const trajectory::FourierSeries& f, const trajectory::FourierSeries& g);

}  // namespace sixbar::io

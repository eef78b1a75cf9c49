#pragma once
// The simulation's files (docs/device.md): `simulation.csv` with exactly the columns
// theta,psi_A,psi_B,psi_C,psi_D,f_A,f_B,f_C,f_D,wrist_x,wrist_y,wrist_z,tip_x,tip_y,tip_z (radians and the
// motion's units), and `errors.json` with keys "A".."D" ({"max","rms"}), "wrist" ({"max","rms","points"}),
// "wingtip" ({"points"}), plus "completed", "events", "steps" and "turns".
#include <filesystem>

#include "device/simulation.h"
#include "io/json_file.h"

namespace sixbar::io {

inline constexpr const char* kSimulationColumns =
    "theta,psi_A,psi_B,psi_C,psi_D,f_A,f_B,f_C,f_D,wrist_x,wrist_y,wrist_z,tip_x,tip_y,tip_z";

void write_simulation_csv(const std::filesystem::path& path, const device::SimulationResult& result);

Json simulation_errors_to_json(const device::SimulationResult& result, const device::SimulationOptions& options);
void write_simulation_errors(const std::filesystem::path& path, const device::SimulationResult& result,
                             const device::SimulationOptions& options);

}  // namespace sixbar::io

#pragma once
// The named situations the simulated unit can be put in, shared by the firmware program and the
// benchmarks so "lab" means the same thing everywhere.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "driftless/sim_hal/sensor_presets.hpp"
#include "driftless/sim_hal/sim_unit.hpp"

namespace driftless::sim {

struct Scenario {
  std::string name;
  std::string description;
  SimUnitConfig unit;
  double default_duration_s = 600.0;
};

std::span<const std::string_view> scenario_names();
std::optional<Scenario> make_scenario(std::string_view name, UnitPreset preset);
// The shock scenario's bias step (+0.05/−0.03/+0.04 °/s gyro, +2/−1.5/+1 mg accel, in S_i), at `at`
// on `sensor` (0 or 1): also what `driftless --fault bias_step@T` injects.
Fault shock_fault(hal::TimeNs at, int sensor);

// A fault of `kind` at `at` on `target` with the parameters a field fault of that kind typically
// has: 10 NACKs; stuck data 0.1 s; a servo stalled 10 s or stopping 10° short; the shock's bias
// step; a bus hung 10 s or held low 0.5 s; another chip's WHO_AM_I (0x70) for 1 s; GYRO_CONFIG's
// FS_SEL bits flipped; the PCA9685 without power 2 s; no data-ready edge for 1 s, or spurious
// ones at 500 Hz for 1 s; the firmware's clock a second ahead.
Fault typical_fault(FaultKind kind, hal::TimeNs at, int target);

std::span<const std::string_view> preset_names();
std::optional<UnitPreset> preset_by_name(std::string_view name);

}  // namespace driftless::sim

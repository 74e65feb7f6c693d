#pragma once
// `driftless --fault KIND@T[:D[:TARGET]]`: a fault of the simulator's fault script, injected into
// the simulated unit at T seconds of its clock, for D seconds where the kind lasts (stuck_data,
// servo_stall), into sensor or servo TARGET (1 or 2, default 1). What else a kind needs takes a
// fixed value (docs/firmware.md): i2c_nack refuses 10 transactions, servo_stop_short stops 10°
// short, bias_step is the shock scenario's step (sim::shock_fault).
#include <optional>
#include <string>
#include <string_view>

#include "driftless/sim_hal/fault_script.hpp"

namespace driftless::app {

// The fault, or nullopt with `error` saying what is wrong with `spec`.
std::optional<sim::Fault> parse_fault(std::string_view spec, std::string& error);

// "i2c_nack, sensor_reset, ..." for help texts and errors.
std::string fault_kind_names();

}  // namespace driftless::app

#pragma once
// `driftless --fault KIND@T[:D[:TARGET]]`: a fault of the simulator's fault script, injected into
// the simulated unit at T seconds of its clock, for D seconds where the kind lasts, into sensor or
// servo TARGET (1, 2 or both, default 1). What else a kind needs takes the typical value
// (sim::typical_fault, docs/firmware.md); a [[fault]] table in the configuration sets it
// (fault_table.hpp).
#include <optional>
#include <string>
#include <string_view>

#include "driftless/sim_hal/fault_script.hpp"

namespace driftless::app {

// The fault, or nullopt with `error` saying what is wrong with `spec`.
std::optional<sim::Fault> parse_fault(std::string_view spec, std::string& error);

// "i2c_nack, sensor_reset, ..." for help texts and errors.
std::string fault_kind_names();

// TARGET as the user writes it: "1", "2" or "both"; nullopt for anything else.
std::optional<int> fault_target_from(std::string_view text);

}  // namespace driftless::app

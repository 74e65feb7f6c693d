#pragma once
// The [[fault]] tables of a unit configuration: the simulated unit's fault script with every
// parameter a kind takes (counts, magnitudes, steps), where `--fault` gives only the typical ones.
//
//   [[fault]]
//   kind = "bias_step"        # sim::FaultKind's name, as --fault spells it
//   at_s = 300                # seconds of the simulated unit's clock
//   target = 2                # 1, 2 or "both" (sensor or servo); not for bus-wide kinds
//   gyro_step_dph = [180, 0, 0]
//   accel_step_mg = [2, 0, 0]
//
// Keys by kind (docs/firmware.md): duration_s (the kinds that last), count (i2c_nack),
// short_by_deg (servo_stop_short), gyro_step_dph and accel_step_mg (bias_step), who_am_i
// (wrong_whoami), register and xor_mask (register_corrupt), rate_hz (drdy_spurious). A key the kind
// does not take is an error, as an unknown key is.
#include <string>
#include <vector>

#include "driftless/firmware/config_file.hpp"
#include "driftless/sim_hal/fault_script.hpp"

namespace driftless::app {

struct FaultTableLoad {
  std::vector<sim::Fault> faults;     // in the file's order; empty when there are issues
  std::vector<fw::ConfigIssue> issues;
};

FaultTableLoad load_fault_tables(const std::string& text, const std::string& source_name);
FaultTableLoad load_fault_tables_file(const std::string& path);

}  // namespace driftless::app

#pragma once
// The real boards behind fw::Board: "linux" (i2c-dev, libgpiod data-ready lines, PCA9685 or
// sysfs PWM servos) and "mcp2221" (a laptop with an MCP2221A USB bridge; data ready polled).
// Opening probes both IMUs and the PCA9685 so a wiring fault is reported with what to check
// before the firmware starts.
#include <memory>
#include <string>

#include "driftless/firmware/board.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/hal/i2c_bus.hpp"

namespace driftless::app {

class HardwareBoard {
 public:
  virtual ~HardwareBoard();
  // Every pointer stays valid for the board's lifetime; `link` is left null for main() to set.
  virtual fw::Board board() = 0;
  virtual std::string describe() const = 0;
};

// Whether this build has the hardware backends (DRIFTLESS_WITH_HARDWARE).
bool hardware_backends_built();

// `hal` is "linux" or "mcp2221". On failure returns null and `error` says what to check.
std::unique_ptr<HardwareBoard> open_hardware_board(const std::string& hal, const fw::UnitConfig& config,
                                                   std::string& error);

// Reads WHO_AM_I of both IMUs and MODE1 of the PCA9685 (when the servos use it) and explains
// a failure in terms of wiring; `bus_name` names the bus in the messages. True when all answer.
bool probe_unit_chips(hal::I2cBus& bus, const fw::UnitConfig& config, const std::string& bus_name, std::string& error);

}  // namespace driftless::app

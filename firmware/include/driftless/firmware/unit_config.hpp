#pragma once
// The whole configuration of a unit, as the configuration file gives it: the estimator's model
// plus how the chips are set up and what the link carries. SI units, except where a field's name
// says otherwise (`_dps`, `_g`, `_us`): those mirror what the chips and servos are specified in.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "driftless/estimator/estimator_config.hpp"
#include "driftless/mavlink/signing.hpp"

namespace driftless::fw {

enum class ImuReadMode : std::uint8_t { fifo, burst };

struct ImuSettings {
  std::array<std::uint8_t, 2> address{0x68, 0x69};
  int gyro_range_dps = 250;  // the finest range: transits saturate, but transits are never used
  int accel_range_g = 4;
  int dlpf_cfg = 3;          // 42 Hz gyro bandwidth at a 200 Hz output rate
  ImuReadMode read_mode = ImuReadMode::fifo;
  // FIFO records with the die temperature (14 bytes) or without (12, less bus traffic; the
  // temperature states then see no temperature and keep ΔT = 0).
  bool fifo_temperature = true;
};

struct ServoSettings {
  std::uint8_t pca9685_address = 0x40;
  std::array<int, 2> channel{0, 1};
  std::array<double, 2> pulse_at_minus_end_us{1000.0, 1000.0};  // pulse at −amplitude
  std::array<double, 2> pulse_at_plus_end_us{2000.0, 2000.0};   // pulse at +amplitude
  bool cut_pulse_at_rest = false;  // stop a cheap servo's jitter while it dwells
};

struct LinkSettings {
  int baud = 921600;
  int highres_decimation = 1;  // HIGHRES_IMU every Nth sample
  int raw_decimation = 1;      // DRIFTLESS_RAW_SAMPLE every Nth sample (1 = replayable)
  double bias_rate_hz = 10.0;
  double status_rate_hz = 1.0;
  std::uint8_t system_id = 1;
  // 1 (MAV_COMP_ID_AUTOPILOT1): the unit is a vehicle of its own to a ground station; beside an
  // autopilot on the same system id, 200 (MAV_COMP_ID_IMU). See heartbeat_identity().
  std::uint8_t component_id = 1;
  // MAVLink 2 signing (docs/mavlink/protocol.md, "Signing"): with a key the unit signs every frame
  // it sends and obeys only commands signed with the same key. The file holds the 32-byte key as
  // 64 hexadecimal digits; relative paths are relative to the configuration file.
  std::string signing_key_file;
  std::optional<mav::SigningKey> signing_key;  // read from signing_key_file (or driftless --signing-key)
  std::uint8_t signing_link_id = 0;
  // Whether unsigned commands are obeyed. Unset: only by a unit without a key; the driftless
  // program refuses them on hardware unless this says true (docs/reliability.md).
  std::optional<bool> accept_unsigned_commands;
};

// Where the chips are on a real board (ignored by the simulated unit).
struct HardwareSettings {
  // i2c-dev bus: a path ("/dev/i2c-1"), a number ("1"), or an adapter name as in
  // /sys/bus/i2c/devices/i2c-N/name (numbers change between boots; names do not).
  std::string i2c_bus = "1";
  // Data-ready lines, found by chip label and line name; an empty chip means: poll on the clock.
  std::string gpio_chip;
  std::array<std::string, 2> data_ready_line{};
  // Servo PWM: "pca9685" (on the I2C bus) or "sysfs" (/sys/class/pwm).
  std::string pwm = "pca9685";
  std::string sysfs_pwm_chip;  // "pwmchip0", or the name of its device
  std::array<int, 2> sysfs_pwm_channel{0, 1};
  // MCP2221A USB bridge: which one (USB serial number; empty: the only one present), bus speed.
  std::string mcp2221_serial;
  int i2c_speed_hz = 400000;
};

// Which calibration file (driftless-calibrate) the unit loads at start. A named file that is
// missing or invalid stops the start; with no file named the unit runs uncalibrated only when
// the configuration says so, because uncalibrated MPU6050s leave hundreds of °/h.
struct CalibrationSettings {
  std::string file;  // relative paths are relative to the configuration file
  bool allow_uncalibrated = false;
};

struct UnitConfig {
  est::EstimatorConfig estimator;
  CalibrationSettings calibration;
  ImuSettings imu;
  ServoSettings servo;
  LinkSettings link;
  HardwareSettings hardware;
};

// A bias message after every this many samples: link.bias_rate_hz as the unit counts it (the
// firmware's stream and driftless-replay's bias.csv both use it, so their rows fall alike).
inline int bias_decimation(const UnitConfig& config) {
  return std::max(1, static_cast<int>(std::lround(config.estimator.sample_rate_hz / config.link.bias_rate_hz)));
}

}  // namespace driftless::fw

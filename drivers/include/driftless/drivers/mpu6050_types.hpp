#pragma once
// The vocabulary of the MPU-6050 driver: its settings, its states, its failure classes and
// counters, and the SI sample it produces.
#include <array>
#include <cstdint>
#include <string_view>

#include "driftless/hal/clock.hpp"

namespace driftless::drv {

enum class GyroRange : std::uint8_t { dps250 = 0, dps500 = 1, dps1000 = 2, dps2000 = 3 };
enum class AccelRange : std::uint8_t { g2 = 0, g4 = 1, g8 = 2, g16 = 3 };

// CONFIG.DLPF_CFG: gyro bandwidth 256/188/98/42/20/10/5 Hz. 0 (and 7) also raise the gyro
// output rate from 1 kHz to 8 kHz.
enum class DigitalLowPass : std::uint8_t { hz256 = 0, hz188 = 1, hz98 = 2, hz42 = 3, hz20 = 4, hz10 = 5, hz5 = 6 };

enum class ReadMode : std::uint8_t {
  fifo,        // samples queue in the 1024-byte FIFO; poll() drains what is there
  data_ready,  // poll() reads the output registers once per new sample (DATA_RDY_INT)
};

struct Mpu6050Config {
  std::uint8_t address = 0x68;
  GyroRange gyro_range = GyroRange::dps500;
  AccelRange accel_range = AccelRange::g4;
  DigitalLowPass dlpf = DigitalLowPass::hz42;
  std::uint8_t sample_rate_divider = 4;  // 1 kHz / (1 + 4) = 200 Hz with the DLPF on
  ReadMode mode = ReadMode::fifo;
  bool fifo_temperature = true;  // 14-byte FIFO records instead of 12
  // Frozen data: this many consecutive samples bit-identical (whole record: accel, temperature,
  // gyro), or no sample for as many periods. A live chip's noise moves some bit on every sample;
  // 4 keeps a false alarm below once in 10^4 hours at any range (docs/drivers.md, "Frozen data").
  std::uint32_t stuck_sample_limit = 4;
  // Frozen this long: the chip is re-initialised (a short freeze is only waited out).
  hal::TimeNs stuck_timeout = 200'000'000;
  hal::TimeNs health_check_interval = 20'000'000;  // one config register read back per interval
  std::uint32_t consecutive_read_failures_before_reset = 10;
  hal::TimeNs reset_timeout = 100'000'000;    // DEVICE_RESET must clear within this
  hal::TimeNs settle_time = 50'000'000;       // after signal path reset: gyro start-up is 30 ms typ
  hal::TimeNs backoff_initial = 10'000'000;   // first retry after a failure
  hal::TimeNs backoff_max = 1'000'000'000;    // the retry delay doubles up to this
};

enum class Mpu6050State : std::uint8_t {
  identify,        // read WHO_AM_I before writing anything to whatever answers the address
  reset,           // write PWR_MGMT_1.DEVICE_RESET
  wait_for_reset,  // poll PWR_MGMT_1 until DEVICE_RESET clears, then wake and reset signal paths
  settle,          // wait for the gyro PLL and signal paths after the resets
  configure,       // write the register table, read all of it back, derive the scales
  running,         // poll() returns samples; one config register is re-checked per interval
  backoff,         // a failure sent the driver here; it retries from identify after a delay
  disabled,        // the configuration is invalid; nothing is sent to the bus
};

enum class Mpu6050Fault : std::uint8_t {
  none,
  bus_nack,          // address or data byte not acknowledged
  bus_error,         // timeout, arbitration, adapter error, unsupported transfer
  whoami_mismatch,   // something else answers the address
  reset_timeout,     // DEVICE_RESET did not clear in time
  config_mismatch,   // a configured register read back different (a chip reset behind our back)
  fifo_overflow,     // INT_STATUS.FIFO_OFLOW or FIFO_COUNT >= 1024: the oldest samples are lost
  fifo_misaligned,   // FIFO_COUNT not a whole number of records: record boundaries are lost
  stuck_data,        // the data froze: identical samples, or no new sample at all
  buffer_too_small,  // caller's buffer holds no sample: nothing read, FIFO left intact
  invalid_config,    // address not 0x68/0x69 or a zero limit in Mpu6050Config
};

std::string_view to_string(Mpu6050State state);
std::string_view to_string(Mpu6050Fault fault);
std::string_view to_string(GyroRange range);
std::string_view to_string(AccelRange range);

// One counter per failure class, never reset by the driver.
struct Mpu6050Counters {
  std::uint32_t bus_nacks = 0;
  std::uint32_t bus_errors = 0;
  std::uint32_t whoami_mismatches = 0;
  std::uint32_t reset_timeouts = 0;
  std::uint32_t config_mismatches = 0;
  std::uint32_t fifo_overflows = 0;
  std::uint32_t fifo_misalignments = 0;
  std::uint32_t stuck_data = 0;     // freezes: counted when found, once until the data moves again
  std::uint32_t resets = 0;         // DEVICE_RESET commands issued, the first included
  std::uint32_t fifo_flushes = 0;   // FIFO resets after start-up, whatever the cause
  std::uint64_t samples = 0;        // samples delivered to callers
  std::uint64_t bus_transactions = 0;
};

// One IMU sample in SI units in the sensor's own axes (the package's X/Y/Z markings).
struct ImuSample {
  hal::TimeNs timestamp = 0;  // estimated sampling instant on the driver's clock: never before it
  // The sample was taken after this instant: the chip held nothing unread then (0: not known).
  // A gap (a lost, withheld or overwritten sample) cannot leave an estimate of the instant that
  // respects both bounds more than one read interval early.
  hal::TimeNs not_before = 0;
  // The read that returned it: when it began, when the chip had certainly latched the FIFO count
  // (or the output registers) it answered with, and how many newer records that count held. With
  // these the data-ready edges say which was this sample's (fw::DataReadyEdges).
  hal::TimeNs read_at = 0;
  hal::TimeNs latched_by = 0;
  std::uint32_t newer_records = 0;
  std::array<double, 3> gyro_radps{};
  std::array<double, 3> accel_mps2{};
  double temp_c = 0.0;
  bool temp_valid = false;  // false when the FIFO carries no temperature
  // Bit-identical to the chip's previous sample: what a frozen chip returns, no new measurement.
  bool repeats_previous = false;
};

// Scale factors derived from what the chip's range registers read back, never from the request.
struct Mpu6050Scales {
  GyroRange gyro_range = GyroRange::dps250;
  AccelRange accel_range = AccelRange::g2;
  double gyro_radps_per_lsb = 0.0;
  double accel_mps2_per_lsb = 0.0;
  hal::TimeNs sample_period = 0;  // from read-back DLPF_CFG and SMPLRT_DIV
};

constexpr double kStandardGravity = 9.80665;
constexpr double kTempLsbPerDegC = 340.0;
constexpr double kTempOffsetDegC = 36.53;

double gyro_lsb_per_dps(GyroRange range);
double accel_lsb_per_g(AccelRange range);
Mpu6050Scales scales_from_registers(std::uint8_t gyro_config, std::uint8_t accel_config, std::uint8_t config,
                                    std::uint8_t smplrt_div);

}  // namespace driftless::drv

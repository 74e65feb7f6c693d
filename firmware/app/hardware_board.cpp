#include "hardware_board.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <utility>

#include <fmt/format.h>

#include "driftless/hal/linux/gpiod_edge_input.hpp"
#include "driftless/hal/linux/i2c_adapter_lookup.hpp"
#include "driftless/hal/linux/i2c_dev_bus.hpp"
#include "driftless/hal/linux/sysfs_pwm.hpp"
#include "driftless/hal/mcp2221/mcp2221_bus.hpp"
#include "driftless/hal/posix/monotonic_clock.hpp"

namespace driftless::app {

HardwareBoard::~HardwareBoard() = default;

bool hardware_backends_built() { return true; }

namespace {

constexpr std::uint8_t kWhoAmIRegister = 0x75;
constexpr std::uint8_t kMpu6050WhoAmI = 0x68;
constexpr std::uint8_t kPca9685Mode1 = 0x00;
constexpr const char* kConsumer = "driftless";
// The name Linux's hid_mcp2221 driver gives the bridge's I2C adapter.
constexpr const char* kKernelMcp2221Adapter = "MCP2221 usb-i2c bridge";

std::string hex(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", value);
  return text;
}

std::string known_part(std::uint8_t who) {
  switch (who) {
    case 0x70: return " (an MPU-6500)";
    case 0x71: return " (an MPU-9250)";
    case 0x73: return " (an MPU-9255)";
    case 0x12: return " (an ICM-20602)";
    case 0x98: return " (an ICM-20689)";
    case 0x00:
    case 0xFF: return " (a blank register: not an InvenSense part, or a stuck bus)";
    default: return "";
  }
}

std::string probe_failure(const std::string& what, bool imu, std::uint8_t address, hal::I2cStatus status,
                          const std::string& bus) {
  switch (status) {
    case hal::I2cStatus::nack_address:
    case hal::I2cStatus::nack_data: {
      std::string advice = "check its wiring: VCC to 3.3 V, GND, SDA and SCL (not swapped) and pull-ups on SDA/SCL";
      advice += imu
                    ? ", and its AD0 pin: low (GND) gives 0x68, high (VCC) gives 0x69; the two sensors need opposite levels"
                    : ", and its A0..A5 address jumpers (all open: 0x40)";
      return "no device acknowledged " + what + " at " + hex(address) + " on " + bus + ": " + advice +
             ". 'i2cdetect -y <bus number>' shows which addresses answer";
    }
    case hal::I2cStatus::timeout:
      return bus + " timed out talking to " + what + " at " + hex(address) +
             ": SDA or SCL is held low (missing pull-ups, a sensor powered from another supply, or a chip stuck "
             "mid-transfer: power-cycle the unit)";
    case hal::I2cStatus::unsupported: return "the adapter of " + bus + " cannot do the register read " + what + " needs";
    default:
      return "bus error on " + bus + " talking to " + what + " at " + hex(address) +
             " (a kernel driver may own the address: 'i2cdetect' shows UU there; noise on long wires; a brown-out "
             "when a servo moves: power the servos separately, with a common ground)";
  }
}

// The signing timestamps' origin: the system's wall clock (NTP or an RTC on the board) less the
// monotonic clock the loop reads.
std::uint64_t unix_usec_at_clock_zero(hal::MonotonicClock& clock) {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  const std::int64_t unix_usec = static_cast<std::int64_t>(now.tv_sec) * 1'000'000 + now.tv_nsec / 1000;
  return static_cast<std::uint64_t>(std::max<std::int64_t>(0, unix_usec - clock.now() / 1000));
}

class LinuxBoard final : public HardwareBoard {
 public:
  std::unique_ptr<hal::linux_dev::I2cDevBus> bus;
  hal::posix::SystemMonotonicClock clock;
  std::array<std::unique_ptr<hal::linux_dev::GpiodEdgeInput>, 2> lines;
  std::array<std::unique_ptr<hal::linux_dev::SysfsPwm>, 2> pwm;

  fw::Board board() override {
    fw::Board b;
    b.i2c = bus.get();
    b.clock = &clock;
    b.unix_usec_at_clock_zero = unix_usec_at_clock_zero(clock);
    for (std::size_t i = 0; i < 2; ++i) {
      b.data_ready[i] = lines[i].get();
      b.servo_pwm[i] = pwm[i].get();
    }
    return b;
  }

  std::string describe() const override {
    std::string text = "linux: I2C " + bus->describe();
    for (std::size_t i = 0; i < 2; ++i) {
      text += fmt::format("; data ready {}: {}", i + 1, lines[i] ? lines[i]->describe() : "polled on the clock");
    }
    if (pwm[0]) {
      text += "; servos on sysfs PWM " + pwm[0]->channel_path() + " and " + pwm[1]->channel_path();
    } else {
      text += "; servos on the PCA9685";
    }
    return text;
  }
};

class Mcp2221Board final : public HardwareBoard {
 public:
  std::unique_ptr<hal::mcp2221::Mcp2221Bus> bus;
  hal::posix::SystemMonotonicClock clock;

  fw::Board board() override {
    fw::Board b;
    b.i2c = bus.get();
    b.clock = &clock;
    b.unix_usec_at_clock_zero = unix_usec_at_clock_zero(clock);
    return b;  // data ready polled on the clock; servos on the PCA9685 behind the bridge
  }

  std::string describe() const override {
    char speed[32];
    std::snprintf(speed, sizeof speed, "%.0f", bus->speed_hz());
    return "mcp2221: " + bus->describe() + " at " + speed +
           " Hz I2C, reads up to 65535 bytes per transaction; data ready polled on the clock; servos on the PCA9685";
  }
};

bool check_pwm_choice(const fw::HardwareSettings& hw, std::string& error) {
  if (hw.pwm != "pca9685" && hw.pwm != "sysfs") {
    error = "[hardware] pwm = \"" + hw.pwm + "\" is neither \"pca9685\" nor \"sysfs\"";
    return false;
  }
  return true;
}

std::unique_ptr<HardwareBoard> open_linux(const fw::UnitConfig& config, std::string& error) {
  const fw::HardwareSettings& hw = config.hardware;
  if (!check_pwm_choice(hw, error)) return nullptr;
  auto board = std::make_unique<LinuxBoard>();
  const std::string device = hal::linux_dev::resolve_i2c_bus(hw.i2c_bus, error);
  if (device.empty()) return nullptr;
  board->bus = hal::linux_dev::I2cDevBus::open(device, error);
  if (!board->bus) return nullptr;
  if (!probe_unit_chips(*board->bus, config, device, error)) return nullptr;

  if (!hw.gpio_chip.empty()) {
    for (std::size_t i = 0; i < 2; ++i) {
      if (hw.data_ready_line[i].empty()) {
        error = "[hardware] gpio_chip is set but data_ready_line" + std::to_string(i + 1) +
                " is empty: give both INT line names, or leave gpio_chip empty to poll";
        return nullptr;
      }
      board->lines[i] = hal::linux_dev::GpiodEdgeInput::open(hw.gpio_chip, hw.data_ready_line[i], hal::Edge::rising,
                                                              kConsumer, error);
      if (!board->lines[i]) {
        error = "MPU6050 " + std::to_string(i + 1) + " data-ready (INT) line: " + error;
        return nullptr;
      }
    }
  }
  if (hw.pwm == "sysfs") {
    for (std::size_t i = 0; i < 2; ++i) {
      board->pwm[i] = hal::linux_dev::SysfsPwm::open(hw.sysfs_pwm_chip, hw.sysfs_pwm_channel[i], error);
      if (!board->pwm[i]) {
        error = "servo " + std::to_string(i + 1) + " PWM: " + error;
        return nullptr;
      }
    }
  }
  return board;
}

std::unique_ptr<HardwareBoard> open_mcp2221(const fw::UnitConfig& config, std::string& error) {
  const fw::HardwareSettings& hw = config.hardware;
  if (!check_pwm_choice(hw, error)) return nullptr;
  if (hw.pwm == "sysfs") {
    error = "--hal mcp2221 drives the servos through the PCA9685 on the bridge's I2C bus: set [hardware] pwm = "
            "\"pca9685\"";
    return nullptr;
  }
  auto board = std::make_unique<Mcp2221Board>();
  hal::mcp2221::Mcp2221Options options;
  options.speed_hz = hw.i2c_speed_hz;
  board->bus = hal::mcp2221::Mcp2221Bus::open(hw.mcp2221_serial, options, error);
  if (!board->bus) {
    for (const auto& adapter : hal::linux_dev::list_i2c_adapters()) {
      if (adapter.name == kKernelMcp2221Adapter) {
        error += " — note: the kernel's hid_mcp2221 driver serves a bridge as /dev/i2c-" +
                 std::to_string(adapter.number) + "; run with --hal linux and i2c_bus = \"" + kKernelMcp2221Adapter +
                 "\" to use it that way";
        break;
      }
    }
    return nullptr;
  }
  if (!probe_unit_chips(*board->bus, config, board->bus->describe(), error)) return nullptr;
  return board;
}

}  // namespace

bool probe_unit_chips(hal::I2cBus& bus, const fw::UnitConfig& config, const std::string& bus_name, std::string& error) {
  for (std::size_t i = 0; i < 2; ++i) {
    const std::uint8_t address = config.imu.address[i];
    const std::string what = "MPU6050 " + std::to_string(i + 1);
    std::uint8_t who = 0;
    if (const hal::I2cStatus s = hal::read_register(bus, address, kWhoAmIRegister, who); s != hal::I2cStatus::ok) {
      error = probe_failure(what, true, address, s, bus_name);
      return false;
    }
    if (who != kMpu6050WhoAmI) {
      error = "the device at " + hex(address) + " on " + bus_name + " answers WHO_AM_I = " + hex(who) +
              known_part(who) + ", not the MPU-6050's 0x68: a different chip, an unsupported clone, or another device "
              "on the same address";
      return false;
    }
  }
  if (config.hardware.pwm == "pca9685") {
    std::uint8_t mode1 = 0;
    if (const hal::I2cStatus s = hal::read_register(bus, config.servo.pca9685_address, kPca9685Mode1, mode1);
        s != hal::I2cStatus::ok) {
      error = probe_failure("the PCA9685 servo controller", false, config.servo.pca9685_address, s, bus_name);
      return false;
    }
  }
  return true;
}

std::unique_ptr<HardwareBoard> open_hardware_board(const std::string& hal, const fw::UnitConfig& config,
                                                   std::string& error) {
  if (hal == "linux") return open_linux(config, error);
  if (hal == "mcp2221") return open_mcp2221(config, error);
  error = "unknown hardware backend \"" + hal + "\" (use \"linux\" or \"mcp2221\")";
  return nullptr;
}

}  // namespace driftless::app

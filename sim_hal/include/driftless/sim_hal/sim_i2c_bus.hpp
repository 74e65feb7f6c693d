#pragma once
// The simulated I2C bus: an {address → device} table behind hal::I2cBus, so drivers run on it
// unchanged. An address with no device NACKs; two devices on one address are a start-up error.
// Transfers take bus time (bits / SCL rate) on the virtual clock, so a driver that polls makes
// progress in simulated time, and the adapter's limits are enforced as a real adapter would.
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "driftless/hal/i2c_bus.hpp"
#include "driftless/sim_hal/virtual_clock.hpp"

namespace driftless::sim {

class SimI2cDevice {
 public:
  virtual ~SimI2cDevice() = default;
  // One transaction that the device acknowledged: write `tx`, then (repeated start) read `rx`.
  virtual hal::I2cStatus on_transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx,
                                     hal::TimeNs t) = 0;
};

struct SimI2cBusConfig {
  hal::I2cCapabilities capabilities{255, 255, true};
  // SMBus adapters: the write half of a write-read is one command byte, and a plain read
  // without a command is a single "receive byte".
  bool smbus_transfer_shapes = false;
  double scl_hz = 400e3;                  // 0: transfers take no simulated time
  hal::TimeNs per_transfer_overhead = 0;  // adapter/driver latency per transfer (USB bridges: ~1 ms)

  static SimI2cBusConfig full_i2c() { return {}; }
  // An SMBus-only adapter (i2c-dev without I2C_FUNC_I2C): I2C block transfers of 32 bytes.
  static SimI2cBusConfig smbus_only() {
    SimI2cBusConfig c;
    c.capabilities = hal::I2cCapabilities{33, 32, true};
    c.smbus_transfer_shapes = true;
    return c;
  }
};

struct I2cDeviceStats {
  std::uint64_t transactions = 0;  // acknowledged transfers
  std::uint64_t bytes_written = 0;
  std::uint64_t bytes_read = 0;
  std::uint64_t nacks = 0;         // address NACKs, injected or not
  std::uint64_t rejected = 0;      // refused by the adapter (shape or length unsupported)
  std::uint64_t bus_errors = 0;    // failed because the bus was held low
};

// Sees every transfer (for traces and determinism checks); runs after the device handled it.
using I2cTap = std::function<void(std::uint8_t address, std::span<const std::uint8_t> tx,
                                  std::span<const std::uint8_t> rx, hal::I2cStatus status)>;

class SimI2cBus final : public hal::I2cBus {
 public:
  explicit SimI2cBus(VirtualClock& clock, SimI2cBusConfig config = {});

  // Throws std::invalid_argument for an address outside 0x08..0x77 or one already taken.
  void attach(std::uint8_t address, SimI2cDevice& device, std::string_view name);

  hal::I2cStatus transfer(std::uint8_t address, std::span<const std::uint8_t> tx,
                          std::span<std::uint8_t> rx) override;
  hal::I2cCapabilities capabilities() const override { return config_.capabilities; }

  // The device at `address` NACKs its next `count` transactions.
  void inject_nack(std::uint8_t address, int count);
  // The next transaction to `address` blocks the caller for `wall_time` of real time (the
  // virtual clock does not move): what a stuck driver does to the firmware's loop.
  void inject_hang(std::uint8_t address, hal::TimeNs wall_time);
  // Until `end` the device at `address` does not answer (NACKs), as a chip without power does.
  void make_absent_until(std::uint8_t address, hal::TimeNs end);
  // Until `end` SDA is held low: every transaction fails with a bus error at its START, whatever
  // the address (the adapter sees the bus busy; it does not wait).
  void hold_low_until(hal::TimeNs end) { held_low_until_ = std::max(held_low_until_, end); }

  const I2cDeviceStats& stats(std::uint8_t address) const { return entries_[address & 0x7F].stats; }
  I2cDeviceStats totals() const;
  // FNV-1a over every transfer (address, bytes both ways, status): equal hashes, equal traffic.
  std::uint64_t traffic_hash() const { return hash_; }
  void set_tap(I2cTap tap) { tap_ = std::move(tap); }
  hal::TimeNs transfer_duration(std::size_t tx_bytes, std::size_t rx_bytes) const;

 private:
  struct Entry {
    SimI2cDevice* device = nullptr;
    std::string name;
    int nacks_pending = 0;
    hal::TimeNs hang_pending = 0;
    hal::TimeNs absent_until = 0;
    I2cDeviceStats stats;
  };
  bool shape_supported(std::size_t tx_bytes, std::size_t rx_bytes) const;
  void hash_transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<const std::uint8_t> rx,
                     hal::I2cStatus status);
  void finish(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<const std::uint8_t> rx,
              hal::I2cStatus status, hal::TimeNs duration);

  VirtualClock& clock_;
  SimI2cBusConfig config_;
  std::array<Entry, 128> entries_{};
  hal::TimeNs held_low_until_ = 0;
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
  I2cTap tap_;
};

}  // namespace driftless::sim

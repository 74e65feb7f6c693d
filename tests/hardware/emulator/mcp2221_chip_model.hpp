#pragma once
// A behavioural model of the MCP2221A's HID command interface, in front of any hal::I2cBus (the
// simulated unit's bus in the tests): one 64-byte command in, one 64-byte response out, with
// the chip's observable rules: writes over 60 bytes arrive in several reports, reads are held
// in the bridge and fetched 60 bytes per get-data report, a write without STOP joins the next
// repeated-start read into one bus transaction, and a NACK or timeout leaves the engine in an
// error state that refuses I2C commands (busy) until the host cancels.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "driftless/hal/i2c_bus.hpp"
#include "driftless/hal/mcp2221/mcp2221_protocol.hpp"

namespace driftless::test {

struct Mcp2221ModelStats {
  std::uint64_t commands = 0;
  std::uint64_t bus_transactions = 0;
  std::uint64_t cancels = 0;
  std::uint64_t refused_busy = 0;
  std::uint64_t largest_read = 0;
};

class Mcp2221ChipModel {
 public:
  explicit Mcp2221ChipModel(hal::I2cBus& bus) : bus_(bus) {}

  // Returns the response report, or nothing for a command the chip would not answer.
  std::optional<hal::mcp2221::Report> handle(const hal::mcp2221::Report& command);

  // Called before every bus transaction (the emulator catches simulated time up to the wall clock).
  void set_before_transfer(std::function<void()> hook) { before_transfer_ = std::move(hook); }
  // The next `polls` get-data commands after a read find no data yet, as a slow bus would.
  void set_get_data_latency(int polls) { get_data_latency_ = polls; }

  std::uint8_t divider() const { return divider_; }
  std::uint8_t engine_state() const { return engine_; }
  const Mcp2221ModelStats& stats() const { return stats_; }

 private:
  hal::mcp2221::Report status(const hal::mcp2221::Report& command);
  hal::mcp2221::Report write(const hal::mcp2221::Report& command);
  hal::mcp2221::Report read(const hal::mcp2221::Report& command);
  hal::mcp2221::Report get_data();
  hal::I2cStatus run(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx);
  void settle(hal::I2cStatus status);
  bool in_error() const;

  hal::I2cBus& bus_;
  std::function<void()> before_transfer_;
  std::uint8_t engine_ = hal::mcp2221::engine_state::idle;
  bool address_nack_ = false;
  std::uint8_t divider_ = 117;  // 100 kHz, the power-up speed
  // A write being assembled from several reports, or a completed write waiting for its read.
  std::uint8_t write_command_ = 0;
  std::uint8_t write_address_ = 0;
  std::uint16_t write_total_ = 0;
  std::vector<std::uint8_t> write_bytes_;
  bool no_stop_pending_ = false;
  // Read data held in the bridge.
  std::vector<std::uint8_t> read_bytes_;
  std::size_t read_offset_ = 0;
  std::uint16_t requested_ = 0;
  std::uint16_t transferred_ = 0;
  int get_data_latency_ = 0;
  int latency_left_ = 0;
  Mcp2221ModelStats stats_;
};

}  // namespace driftless::test

#pragma once
// An I2C bus behind an MCP2221A USB-HID bridge. The chip cannot tag its answers, so every
// command waits for its own response before the next is sent (strict lockstep); a command
// that fails or times out is followed by a cancel, which frees the bridge's I2C engine and
// the bus. Reads of up to 65535 bytes are one bus transaction: one read command, then one
// get-data report per 60 bytes, so the MPU6050 FIFO comes over in a single transfer.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "driftless/hal/i2c_bus.hpp"
#include "driftless/hal/mcp2221/mcp2221_protocol.hpp"

namespace driftless::hal::mcp2221 {

// Where reports go: hidapi for a real (or uhid-emulated) bridge, an in-process model in tests.
class ReportTransport {
 public:
  virtual ~ReportTransport() = default;
  virtual bool send(const Report& report) = 0;
  // 1: a report arrived; 0: none within `timeout_ms`; -1: the device is gone or failed.
  virtual int receive(Report& report, int timeout_ms) = 0;
};

struct Mcp2221Counters {
  std::uint64_t reports_sent = 0;
  std::uint64_t transfers = 0;
  std::uint64_t cancels = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t stray_reports = 0;  // late answers to a command that had already timed out
  std::uint64_t busy_retries = 0;
};

struct Mcp2221Options {
  int speed_hz = 400000;
  int response_timeout_ms = 100;  // one report round trip; USB full speed answers in 1–2 ms
  int transfer_timeout_ms = 250;  // the whole transfer, plus the bus time of its bytes
};

class Mcp2221Bus final : public I2cBus {
 public:
  // Opens the bridge with USB serial number `serial` ("" = the only one present) through
  // hidapi, cancels any transfer left running, and sets the bus speed.
  static std::unique_ptr<Mcp2221Bus> open(const std::string& serial, const Mcp2221Options& options,
                                          std::string& error);
  // The same over any transport (tests). Returns null with `error` set if the bridge does not
  // answer or refuses the speed.
  static std::unique_ptr<Mcp2221Bus> attach(std::unique_ptr<ReportTransport> transport, const Mcp2221Options& options,
                                            std::string description, std::string& error);

  I2cStatus transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  I2cCapabilities capabilities() const override { return {kMaxTransferBytes, kMaxTransferBytes, true}; }

  const Mcp2221Counters& counters() const { return counters_; }
  const std::string& describe() const { return description_; }
  double speed_hz() const { return speed_hz_; }

 private:
  Mcp2221Bus(std::unique_ptr<ReportTransport> transport, const Mcp2221Options& options, std::string description);
  bool initialise(std::string& error);
  // One request/response pair. Skips reports that do not echo `request[0]`.
  I2cStatus exchange(const Report& request, Report& response);
  I2cStatus write_phase(std::uint8_t cmd, std::uint8_t address, std::span<const std::uint8_t> tx);
  I2cStatus read_phase(std::uint8_t cmd, std::uint8_t address, std::span<std::uint8_t> rx);
  I2cStatus wait_until_idle(bool& address_nack);
  I2cStatus failed_command_status();
  void cancel();
  void drain();
  bool expired() const;
  void start_deadline(std::size_t bytes);

  std::unique_ptr<ReportTransport> transport_;
  Mcp2221Options options_;
  std::string description_;
  double speed_hz_ = 0.0;
  Mcp2221Counters counters_;
  bool resync_needed_ = false;
  std::int64_t deadline_ns_ = 0;
};

}  // namespace driftless::hal::mcp2221

#pragma once
// The MCP2221A's HID command set for I2C (datasheet DS20005565, section 3.1): every exchange is
// one 64-byte output report answered by one 64-byte input report whose byte 0 echoes the
// command. Pure encoding and decoding, so the byte layout is testable without a device.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "driftless/hal/i2c_bus.hpp"

namespace driftless::hal::mcp2221 {

constexpr std::uint16_t kVendorId = 0x04D8;
constexpr std::uint16_t kProductId = 0x00DD;
constexpr std::size_t kReportBytes = 64;
constexpr std::size_t kDataBytesPerReport = 60;  // user data per write or get-data report
constexpr std::size_t kMaxTransferBytes = 65535;  // 16-bit length field
constexpr double kSystemClockHz = 12e6;

using Report = std::array<std::uint8_t, kReportBytes>;

namespace command {
constexpr std::uint8_t status_set_parameters = 0x10;
constexpr std::uint8_t i2c_get_data = 0x40;
constexpr std::uint8_t gpio_set = 0x50;
constexpr std::uint8_t gpio_get = 0x51;
constexpr std::uint8_t i2c_write = 0x90;                 // START, address, data, STOP
constexpr std::uint8_t i2c_read = 0x91;                  // START, address+R, data, STOP
constexpr std::uint8_t i2c_write_repeated_start = 0x92;  // repeated START, address, data, STOP
constexpr std::uint8_t i2c_read_repeated_start = 0x93;   // repeated START, address+R, data, STOP
constexpr std::uint8_t i2c_write_no_stop = 0x94;         // START, address, data, no STOP
}  // namespace command

// Byte 2 of the status report and of the I2C command responses: the I2C engine's state.
namespace engine_state {
constexpr std::uint8_t idle = 0x00;
constexpr std::uint8_t start_timeout = 0x12;
constexpr std::uint8_t address_sent = 0x21;
constexpr std::uint8_t address_timeout = 0x23;
constexpr std::uint8_t address_nack = 0x25;
constexpr std::uint8_t waiting_for_data = 0x41;
constexpr std::uint8_t write_data_timeout = 0x44;
constexpr std::uint8_t write_done_no_stop = 0x45;
constexpr std::uint8_t read_partial = 0x54;
constexpr std::uint8_t read_complete = 0x55;
constexpr std::uint8_t stop_timeout = 0x62;
}  // namespace engine_state

constexpr std::uint8_t kCancelTransfer = 0x10;        // status command, byte 2
constexpr std::uint8_t kSetSpeed = 0x20;              // status command, byte 3 (divider in byte 4)
constexpr std::uint8_t kCancelMarked = 0x10;          // status response, byte 2
constexpr std::uint8_t kCancelWhileIdle = 0x11;
constexpr std::uint8_t kSpeedAccepted = 0x20;         // status response, byte 3
constexpr std::uint8_t kSpeedRefused = 0x21;
constexpr std::uint8_t kAddressNackFlag = 0x40;       // status response, byte 20
constexpr std::uint8_t kResponseOk = 0x00;            // byte 1
constexpr std::uint8_t kResponseBusy = 0x01;          // byte 1 of an I2C command response
constexpr std::uint8_t kGetDataError = 0x41;          // byte 1 of a get-data response
constexpr std::uint8_t kGetDataInvalidCount = 127;    // byte 3 of a get-data response

// divider = 12 MHz / speed − 3 (what Linux's hid-mcp2221 uses); none outside 47 kHz … 400 kHz.
std::optional<std::uint8_t> speed_divider(int speed_hz);
double speed_for_divider(std::uint8_t divider);

Report encode_status(bool cancel, std::optional<std::uint8_t> divider);
// `command` is one of the write commands; `total_length` is the whole write, `chunk` this
// report's share (at most 60 bytes).
Report encode_i2c_write(std::uint8_t command, std::uint8_t address7, std::uint16_t total_length,
                        std::span<const std::uint8_t> chunk);
Report encode_i2c_read(std::uint8_t command, std::uint8_t address7, std::uint16_t length);
Report encode_get_data();

struct StatusResponse {
  bool echo_ok;            // byte 0 is 0x10 and byte 1 is 0x00
  std::uint8_t cancel;     // byte 2
  std::uint8_t speed;      // byte 3
  std::uint8_t divider_set;  // byte 4
  std::uint8_t engine;     // byte 8
  std::uint16_t requested_length;    // bytes 9–10
  std::uint16_t transferred_length;  // bytes 11–12
  std::uint8_t current_divider;      // byte 14
  bool address_nack;       // byte 20 bit 6
  bool scl_high;           // byte 22
  bool sda_high;           // byte 23
};
StatusResponse decode_status(const Report& report);

struct CommandResponse {
  bool echo_ok;      // byte 0 echoes the command
  bool accepted;     // byte 1 is 0x00 (0x01: engine busy, command not taken)
  std::uint8_t engine;  // byte 2
};
CommandResponse decode_command_response(std::uint8_t command, const Report& report);

struct GetDataResponse {
  bool echo_ok;
  bool error;          // byte 1 is 0x41
  std::uint8_t engine;  // byte 2
  std::uint8_t count;   // byte 3: 0..60, or 127 = error, data invalid
  std::span<const std::uint8_t> data;  // bytes 4.., `count` of them when valid
};
GetDataResponse decode_get_data(const Report& report);

// The I2C status an engine state means once a transfer has stopped in it; ok for idle.
I2cStatus status_for_engine_state(std::uint8_t engine);
bool is_timeout_state(std::uint8_t engine);

}  // namespace driftless::hal::mcp2221

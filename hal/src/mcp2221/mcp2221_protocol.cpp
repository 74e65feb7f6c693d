#include "driftless/hal/mcp2221/mcp2221_protocol.hpp"

#include <algorithm>
#include <cmath>

namespace driftless::hal::mcp2221 {

std::optional<std::uint8_t> speed_divider(int speed_hz) {
  if (speed_hz < 47000 || speed_hz > 400000) return std::nullopt;
  const long divider = std::lround(kSystemClockHz / speed_hz) - 3;
  if (divider < 0 || divider > 255) return std::nullopt;
  return static_cast<std::uint8_t>(divider);
}

double speed_for_divider(std::uint8_t divider) { return kSystemClockHz / (divider + 3.0); }

Report encode_status(bool cancel, std::optional<std::uint8_t> divider) {
  Report r{};
  r[0] = command::status_set_parameters;
  if (cancel) r[2] = kCancelTransfer;
  if (divider) {
    r[3] = kSetSpeed;
    r[4] = *divider;
  }
  return r;
}

Report encode_i2c_write(std::uint8_t cmd, std::uint8_t address7, std::uint16_t total_length,
                        std::span<const std::uint8_t> chunk) {
  Report r{};
  r[0] = cmd;
  r[1] = static_cast<std::uint8_t>(total_length & 0xFF);
  r[2] = static_cast<std::uint8_t>(total_length >> 8);
  r[3] = static_cast<std::uint8_t>(address7 << 1);  // 8-bit form, even: write
  std::copy_n(chunk.begin(), std::min(chunk.size(), kDataBytesPerReport), r.begin() + 4);
  return r;
}

Report encode_i2c_read(std::uint8_t cmd, std::uint8_t address7, std::uint16_t length) {
  Report r{};
  r[0] = cmd;
  r[1] = static_cast<std::uint8_t>(length & 0xFF);
  r[2] = static_cast<std::uint8_t>(length >> 8);
  r[3] = static_cast<std::uint8_t>((address7 << 1) | 1);  // odd: read
  return r;
}

Report encode_get_data() {
  Report r{};
  r[0] = command::i2c_get_data;
  return r;
}

StatusResponse decode_status(const Report& r) {
  StatusResponse s{};
  s.echo_ok = r[0] == command::status_set_parameters && r[1] == kResponseOk;
  s.cancel = r[2];
  s.speed = r[3];
  s.divider_set = r[4];
  s.engine = r[8];
  s.requested_length = static_cast<std::uint16_t>(r[9] | (r[10] << 8));
  s.transferred_length = static_cast<std::uint16_t>(r[11] | (r[12] << 8));
  s.current_divider = r[14];
  s.address_nack = (r[20] & kAddressNackFlag) != 0;
  s.scl_high = r[22] != 0;
  s.sda_high = r[23] != 0;
  return s;
}

CommandResponse decode_command_response(std::uint8_t cmd, const Report& r) {
  return {r[0] == cmd, r[1] == kResponseOk, r[2]};
}

GetDataResponse decode_get_data(const Report& r) {
  GetDataResponse g{};
  g.echo_ok = r[0] == command::i2c_get_data;
  g.error = r[1] == kGetDataError;
  g.engine = r[2];
  g.count = r[3];
  const std::size_t valid = g.count <= kDataBytesPerReport ? g.count : 0;
  g.data = std::span<const std::uint8_t>(r.data() + 4, valid);
  return g;
}

bool is_timeout_state(std::uint8_t engine) {
  return engine == engine_state::start_timeout || engine == engine_state::stop_timeout ||
         engine == engine_state::address_timeout || engine == engine_state::write_data_timeout;
}

I2cStatus status_for_engine_state(std::uint8_t engine) {
  if (engine == engine_state::idle) return I2cStatus::ok;
  if (engine == engine_state::address_nack) return I2cStatus::nack_address;
  if (is_timeout_state(engine)) return I2cStatus::timeout;
  return I2cStatus::bus_error;
}

}  // namespace driftless::hal::mcp2221

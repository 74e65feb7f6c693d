#include "driftless/hal/mcp2221/mcp2221_bus.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <utility>

namespace driftless::hal::mcp2221 {
namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// The engine needs a moment between polls; a real bridge answers each report in about 1 ms.
void pause_briefly() { std::this_thread::sleep_for(std::chrono::microseconds(200)); }

}  // namespace

Mcp2221Bus::Mcp2221Bus(std::unique_ptr<ReportTransport> transport, const Mcp2221Options& options,
                       std::string description)
    : transport_(std::move(transport)), options_(options), description_(std::move(description)) {}

std::unique_ptr<Mcp2221Bus> Mcp2221Bus::attach(std::unique_ptr<ReportTransport> transport,
                                               const Mcp2221Options& options, std::string description,
                                               std::string& error) {
  std::unique_ptr<Mcp2221Bus> bus(new Mcp2221Bus(std::move(transport), options, std::move(description)));
  if (!bus->initialise(error)) return nullptr;
  return bus;
}

bool Mcp2221Bus::expired() const { return steady_ns() > deadline_ns_; }

void Mcp2221Bus::start_deadline(std::size_t bytes) {
  // Nine bit times per byte at the slowest speed the bridge runs, twice over for margin.
  const double bus_s = 2.0 * 9.0 * static_cast<double>(bytes) / 47000.0;
  deadline_ns_ = steady_ns() + static_cast<std::int64_t>(options_.transfer_timeout_ms) * 1'000'000 +
                 static_cast<std::int64_t>(bus_s * 1e9);
}

bool Mcp2221Bus::initialise(std::string& error) {
  start_deadline(0);
  drain();
  Report response{};
  if (exchange(encode_status(false, std::nullopt), response) != I2cStatus::ok) {
    error = "the MCP2221A (" + description_ + ") does not answer its status command: unplug and replug it";
    return false;
  }
  if (decode_status(response).engine != engine_state::idle) cancel();
  const auto divider = speed_divider(options_.speed_hz);
  if (!divider) {
    error = "i2c_speed_hz = " + std::to_string(options_.speed_hz) + " is outside what the MCP2221A can do (47000…400000)";
    return false;
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    start_deadline(0);
    if (exchange(encode_status(false, divider), response) != I2cStatus::ok) break;
    const StatusResponse s = decode_status(response);
    if (s.speed == kSpeedAccepted) {
      speed_hz_ = speed_for_divider(*divider);
      if (!s.scl_high || !s.sda_high) {
        error = std::string("the MCP2221A sees ") + (!s.scl_high ? "SCL" : "SDA") +
                " held low: check the pull-up resistors (4.7 kΩ to 3.3 V on SDA and SCL) and that no device "
                "is stuck mid-transfer (power-cycle the sensors)";
        return false;
      }
      return true;
    }
    cancel();  // 0x21: a transfer was in progress; free the engine and try once more
  }
  error = "the MCP2221A (" + description_ + ") refused the I2C speed setting";
  return false;
}

void Mcp2221Bus::drain() {
  Report stray{};
  while (transport_->receive(stray, 0) == 1) ++counters_.stray_reports;
  resync_needed_ = false;
}

I2cStatus Mcp2221Bus::exchange(const Report& request, Report& response) {
  if (resync_needed_) drain();
  ++counters_.reports_sent;
  if (!transport_->send(request)) return I2cStatus::bus_error;
  for (;;) {
    const std::int64_t left_ms = (deadline_ns_ - steady_ns()) / 1'000'000;
    const int wait_ms = static_cast<int>(std::max<std::int64_t>(
        1, std::min<std::int64_t>(left_ms, options_.response_timeout_ms)));
    const int got = transport_->receive(response, wait_ms);
    if (got < 0) return I2cStatus::bus_error;
    if (got == 0) {
      ++counters_.timeouts;
      resync_needed_ = true;  // its answer may still come; it must not be taken for the next one's
      return I2cStatus::timeout;
    }
    if (response[0] == request[0]) return I2cStatus::ok;
    ++counters_.stray_reports;
  }
}

void Mcp2221Bus::cancel() {
  ++counters_.cancels;
  const std::int64_t saved_deadline = deadline_ns_;
  deadline_ns_ = steady_ns() + static_cast<std::int64_t>(options_.response_timeout_ms) * 3'000'000;
  Report response{};
  if (exchange(encode_status(true, std::nullopt), response) == I2cStatus::ok) {
    // The release takes a few hundred microseconds at the transfer's speed.
    bool nack = false;
    wait_until_idle(nack);
  }
  deadline_ns_ = saved_deadline;
}

I2cStatus Mcp2221Bus::wait_until_idle(bool& address_nack) {
  Report response{};
  for (;;) {
    if (const I2cStatus s = exchange(encode_status(false, std::nullopt), response); s != I2cStatus::ok) return s;
    const StatusResponse status = decode_status(response);
    if (!status.echo_ok) return I2cStatus::bus_error;
    address_nack = status.address_nack || status.engine == engine_state::address_nack;
    if (address_nack) return I2cStatus::nack_address;
    if (is_timeout_state(status.engine)) return I2cStatus::timeout;
    if (status.engine == engine_state::idle) return I2cStatus::ok;
    if (expired()) return I2cStatus::timeout;
    pause_briefly();
  }
}

// After a command the bridge did not take, the status report says why.
I2cStatus Mcp2221Bus::failed_command_status() {
  Report response{};
  if (exchange(encode_status(false, std::nullopt), response) != I2cStatus::ok) return I2cStatus::timeout;
  const StatusResponse status = decode_status(response);
  if (status.address_nack || status.engine == engine_state::address_nack) return I2cStatus::nack_address;
  if (is_timeout_state(status.engine)) return I2cStatus::timeout;
  return I2cStatus::bus_error;
}

I2cStatus Mcp2221Bus::write_phase(std::uint8_t cmd, std::uint8_t address, std::span<const std::uint8_t> tx) {
  const auto total = static_cast<std::uint16_t>(tx.size());
  Report response{};
  for (std::size_t offset = 0; offset < tx.size();) {
    const std::size_t n = std::min(kDataBytesPerReport, tx.size() - offset);
    if (const I2cStatus s = exchange(encode_i2c_write(cmd, address, total, tx.subspan(offset, n)), response);
        s != I2cStatus::ok) {
      return s;
    }
    const CommandResponse ack = decode_command_response(cmd, response);
    if (!ack.accepted) {
      // Later chunks may find the engine still clocking out the previous one: try again.
      if (offset > 0 && response[1] == kResponseBusy && !expired()) {
        ++counters_.busy_retries;
        pause_briefly();
        continue;
      }
      return failed_command_status();
    }
    offset += n;
  }
  return I2cStatus::ok;
}

I2cStatus Mcp2221Bus::read_phase(std::uint8_t cmd, std::uint8_t address, std::span<std::uint8_t> rx) {
  Report response{};
  if (const I2cStatus s = exchange(encode_i2c_read(cmd, address, static_cast<std::uint16_t>(rx.size())), response);
      s != I2cStatus::ok) {
    return s;
  }
  if (!decode_command_response(cmd, response).accepted) return failed_command_status();
  std::size_t received = 0;
  while (received < rx.size()) {
    if (const I2cStatus s = exchange(encode_get_data(), response); s != I2cStatus::ok) return s;
    const GetDataResponse data = decode_get_data(response);
    if (data.engine == engine_state::address_nack) return I2cStatus::nack_address;
    if (data.count == kGetDataInvalidCount) return failed_command_status();
    if (!data.error && data.count > 0 &&
        (data.engine == engine_state::read_partial || data.engine == engine_state::read_complete)) {
      if (data.count > rx.size() - received) return I2cStatus::bus_error;  // more than asked: out of step
      std::copy(data.data.begin(), data.data.end(), rx.begin() + static_cast<std::ptrdiff_t>(received));
      received += data.count;
      continue;
    }
    // Nothing buffered yet: the engine is still clocking the bytes in.
    if (is_timeout_state(data.engine)) return I2cStatus::timeout;
    if (expired()) return I2cStatus::timeout;
    pause_briefly();
  }
  return I2cStatus::ok;
}

I2cStatus Mcp2221Bus::transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  if (address > 0x7F || (tx.empty() && rx.empty()) || tx.size() > kMaxTransferBytes || rx.size() > kMaxTransferBytes) {
    return I2cStatus::unsupported;
  }
  ++counters_.transfers;
  start_deadline(tx.size() + rx.size());
  I2cStatus status = I2cStatus::ok;
  if (rx.empty()) {
    status = write_phase(command::i2c_write, address, tx);
    if (status == I2cStatus::ok) {
      bool nack = false;
      status = wait_until_idle(nack);
    }
  } else if (tx.empty()) {
    status = read_phase(command::i2c_read, address, rx);
  } else {
    status = write_phase(command::i2c_write_no_stop, address, tx);
    if (status == I2cStatus::ok) status = read_phase(command::i2c_read_repeated_start, address, rx);
  }
  if (status != I2cStatus::ok) cancel();
  return status;
}

}  // namespace driftless::hal::mcp2221

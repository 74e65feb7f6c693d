#include "mcp2221_chip_model.hpp"

#include <algorithm>

namespace driftless::test {
using namespace hal::mcp2221;

bool Mcp2221ChipModel::in_error() const {
  return engine_ == engine_state::address_nack || is_timeout_state(engine_) || engine_ == 0x7F;
}

std::optional<Report> Mcp2221ChipModel::handle(const Report& command) {
  ++stats_.commands;
  switch (command[0]) {
    case command::status_set_parameters: return status(command);
    case command::i2c_write:
    case command::i2c_write_no_stop:
    case command::i2c_write_repeated_start: return write(command);
    case command::i2c_read:
    case command::i2c_read_repeated_start: return read(command);
    case command::i2c_get_data: return get_data();
    case command::gpio_get:
    case command::gpio_set: {
      // The model's GP pins all carry their alternate functions: none is a GPIO.
      Report r{};
      r[0] = command[0];
      for (std::size_t i = 2; i < 10; ++i) r[i] = 0xEE;
      return r;
    }
    default: {
      Report r{};
      r[0] = command[0];
      r[1] = 0x02;  // command not supported
      return r;
    }
  }
}

Report Mcp2221ChipModel::status(const Report& command) {
  Report r{};
  r[0] = command::status_set_parameters;
  if (command[2] == kCancelTransfer) {
    ++stats_.cancels;
    const bool active = engine_ != engine_state::idle || no_stop_pending_ || !write_bytes_.empty();
    r[2] = active ? kCancelMarked : kCancelWhileIdle;
    engine_ = engine_state::idle;
    address_nack_ = false;
    write_bytes_.clear();
    no_stop_pending_ = false;
    read_bytes_.clear();
    read_offset_ = 0;
  }
  if (command[3] == kSetSpeed) {
    if (engine_ == engine_state::idle && write_bytes_.empty()) {
      divider_ = command[4];
      r[3] = kSpeedAccepted;
      r[4] = divider_;
    } else {
      r[3] = kSpeedRefused;
    }
  }
  r[8] = engine_;
  r[9] = static_cast<std::uint8_t>(requested_ & 0xFF);
  r[10] = static_cast<std::uint8_t>(requested_ >> 8);
  r[11] = static_cast<std::uint8_t>(transferred_ & 0xFF);
  r[12] = static_cast<std::uint8_t>(transferred_ >> 8);
  r[13] = static_cast<std::uint8_t>(std::min<std::size_t>(read_bytes_.size() - read_offset_, 60));
  r[14] = divider_;
  r[20] = address_nack_ ? kAddressNackFlag : 0;
  r[22] = 1;  // SCL high: pulled up, idle
  r[23] = 1;  // SDA high
  return r;
}

hal::I2cStatus Mcp2221ChipModel::run(std::uint8_t address, std::span<const std::uint8_t> tx,
                                     std::span<std::uint8_t> rx) {
  if (before_transfer_) before_transfer_();
  ++stats_.bus_transactions;
  stats_.largest_read = std::max<std::uint64_t>(stats_.largest_read, rx.size());
  return bus_.transfer(address, tx, rx);
}

void Mcp2221ChipModel::settle(hal::I2cStatus status) {
  switch (status) {
    case hal::I2cStatus::ok: engine_ = engine_state::idle; break;
    case hal::I2cStatus::nack_address:
    case hal::I2cStatus::nack_data:
      engine_ = engine_state::address_nack;
      address_nack_ = true;
      break;
    case hal::I2cStatus::timeout: engine_ = engine_state::write_data_timeout; break;
    case hal::I2cStatus::bus_error:
    case hal::I2cStatus::unsupported: engine_ = 0x7F; break;
  }
}

Report Mcp2221ChipModel::write(const Report& command) {
  Report r{};
  r[0] = command[0];
  r[2] = engine_;
  const auto total = static_cast<std::uint16_t>(command[1] | (command[2] << 8));
  const bool continuing = !write_bytes_.empty() && write_command_ == command[0] && write_total_ == total &&
                          write_bytes_.size() < write_total_;
  if (in_error() || (!continuing && (engine_ != engine_state::idle && !no_stop_pending_))) {
    ++stats_.refused_busy;
    r[1] = kResponseBusy;
    return r;
  }
  if (!continuing) {
    if (no_stop_pending_) {
      // A START after a write without STOP: the held write goes out on its own first.
      no_stop_pending_ = false;
      settle(run(write_address_, write_bytes_, {}));
      if (in_error()) {
        r[1] = kResponseBusy;
        return r;
      }
    }
    write_command_ = command[0];
    write_address_ = static_cast<std::uint8_t>(command[3] >> 1);
    write_total_ = total;
    write_bytes_.clear();
    requested_ = total;
    transferred_ = 0;
  }
  const std::size_t n = std::min<std::size_t>(kDataBytesPerReport, write_total_ - write_bytes_.size());
  write_bytes_.insert(write_bytes_.end(), command.begin() + 4, command.begin() + 4 + static_cast<std::ptrdiff_t>(n));
  r[1] = kResponseOk;
  if (write_bytes_.size() < write_total_) {
    engine_ = engine_state::waiting_for_data;
    return r;
  }
  if (write_command_ == command::i2c_write_no_stop) {
    no_stop_pending_ = true;
    engine_ = engine_state::write_done_no_stop;
    return r;
  }
  settle(run(write_address_, write_bytes_, {}));
  transferred_ = engine_ == engine_state::idle ? write_total_ : 0;
  write_bytes_.clear();
  return r;
}

Report Mcp2221ChipModel::read(const Report& command) {
  Report r{};
  r[0] = command[0];
  r[2] = engine_;
  if (in_error() || (engine_ != engine_state::idle && !no_stop_pending_)) {
    ++stats_.refused_busy;
    r[1] = kResponseBusy;
    return r;
  }
  const auto length = static_cast<std::uint16_t>(command[1] | (command[2] << 8));
  const auto address = static_cast<std::uint8_t>(command[3] >> 1);
  std::vector<std::uint8_t> tx;
  if (no_stop_pending_) {
    if (command[0] == command::i2c_read_repeated_start && write_address_ == address) {
      tx = write_bytes_;
    } else {
      settle(run(write_address_, write_bytes_, {}));
    }
    no_stop_pending_ = false;
    write_bytes_.clear();
  }
  requested_ = length;
  transferred_ = 0;
  read_bytes_.assign(length, 0);
  read_offset_ = 0;
  latency_left_ = get_data_latency_;
  r[1] = kResponseOk;
  if (!in_error()) settle(run(address, tx, read_bytes_));
  if (in_error()) {
    read_bytes_.clear();
  } else {
    engine_ = engine_state::read_partial;
    transferred_ = length;
  }
  return r;
}

Report Mcp2221ChipModel::get_data() {
  Report r{};
  r[0] = command::i2c_get_data;
  if (in_error()) {
    r[1] = kGetDataError;
    r[2] = engine_;
    r[3] = kGetDataInvalidCount;
    return r;
  }
  if (engine_ != engine_state::read_partial) {
    r[1] = kGetDataError;
    r[2] = engine_;
    r[3] = kGetDataInvalidCount;
    return r;
  }
  if (latency_left_ > 0) {
    --latency_left_;
    r[1] = kGetDataError;
    r[2] = engine_state::read_partial;
    r[3] = 0;
    return r;
  }
  const std::size_t n = std::min(kDataBytesPerReport, read_bytes_.size() - read_offset_);
  std::copy_n(read_bytes_.begin() + static_cast<std::ptrdiff_t>(read_offset_), n, r.begin() + 4);
  read_offset_ += n;
  const bool done = read_offset_ >= read_bytes_.size();
  r[1] = kResponseOk;
  r[2] = done ? engine_state::read_complete : engine_state::read_partial;
  r[3] = static_cast<std::uint8_t>(n);
  if (done) {
    engine_ = engine_state::idle;
    read_bytes_.clear();
    read_offset_ = 0;
  }
  return r;
}

}  // namespace driftless::test

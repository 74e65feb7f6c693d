#include "driftless/sim_hal/sim_i2c_bus.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

namespace driftless::sim {

SimI2cBus::SimI2cBus(VirtualClock& clock, SimI2cBusConfig config) : clock_(clock), config_(config) {
  if (config_.scl_hz < 0.0 || config_.per_transfer_overhead < 0) {
    throw std::invalid_argument("SimI2cBus: negative SCL rate or transfer overhead");
  }
}

void SimI2cBus::attach(std::uint8_t address, SimI2cDevice& device, std::string_view name) {
  // 0x00..0x07 and 0x78..0x7F are reserved by the I2C specification.
  if (address < 0x08 || address > 0x77) {
    throw std::invalid_argument("SimI2cBus: reserved I2C address for " + std::string(name));
  }
  Entry& entry = entries_[address];
  if (entry.device != nullptr) {
    throw std::invalid_argument("SimI2cBus: " + std::string(name) + " and " + entry.name +
                                " both claim the same address");
  }
  entry.device = &device;
  entry.name = name;
}

void SimI2cBus::inject_nack(std::uint8_t address, int count) {
  if (count > 0) entries_[address & 0x7F].nacks_pending += count;
}

void SimI2cBus::inject_hang(std::uint8_t address, hal::TimeNs wall_time) {
  if (wall_time > 0) entries_[address & 0x7F].hang_pending = wall_time;
}

void SimI2cBus::make_absent_until(std::uint8_t address, hal::TimeNs end) {
  Entry& entry = entries_[address & 0x7F];
  entry.absent_until = std::max(entry.absent_until, end);
}

I2cDeviceStats SimI2cBus::totals() const {
  I2cDeviceStats sum;
  for (const Entry& e : entries_) {
    sum.transactions += e.stats.transactions;
    sum.bytes_written += e.stats.bytes_written;
    sum.bytes_read += e.stats.bytes_read;
    sum.nacks += e.stats.nacks;
    sum.rejected += e.stats.rejected;
    sum.bus_errors += e.stats.bus_errors;
  }
  return sum;
}

hal::TimeNs SimI2cBus::transfer_duration(std::size_t tx_bytes, std::size_t rx_bytes) const {
  // START, address+R/W and ACK (9 bits) per phase, 9 bits per data byte, one STOP.
  std::size_t bits = 1;
  if (tx_bytes > 0 || rx_bytes == 0) bits += 1 + 9 + 9 * tx_bytes;
  if (rx_bytes > 0) bits += 1 + 9 + 9 * rx_bytes;
  hal::TimeNs duration = config_.per_transfer_overhead;
  if (config_.scl_hz > 0.0) {
    duration += static_cast<hal::TimeNs>(std::llround(static_cast<double>(bits) * 1e9 / config_.scl_hz));
  }
  return duration;
}

bool SimI2cBus::shape_supported(std::size_t tx_bytes, std::size_t rx_bytes) const {
  const hal::I2cCapabilities& caps = config_.capabilities;
  if (tx_bytes > caps.max_write_bytes || rx_bytes > caps.max_read_bytes) return false;
  if (tx_bytes > 0 && rx_bytes > 0) {
    if (!caps.combined_write_read) return false;
    if (config_.smbus_transfer_shapes && tx_bytes != 1) return false;
  }
  if (config_.smbus_transfer_shapes && tx_bytes == 0 && rx_bytes > 1) return false;
  return true;
}

void SimI2cBus::hash_transfer(std::uint8_t address, std::span<const std::uint8_t> tx,
                              std::span<const std::uint8_t> rx, hal::I2cStatus status) {
  auto mix = [this](std::uint8_t byte) {
    hash_ ^= byte;
    hash_ *= 0x100000001b3ULL;
  };
  mix(address);
  mix(static_cast<std::uint8_t>(tx.size()));
  for (std::uint8_t b : tx) mix(b);
  mix(static_cast<std::uint8_t>(rx.size()));
  for (std::uint8_t b : rx) mix(b);
  mix(static_cast<std::uint8_t>(status));
}

void SimI2cBus::finish(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<const std::uint8_t> rx,
                       hal::I2cStatus status, hal::TimeNs duration) {
  hash_transfer(address, tx, rx, status);
  if (tap_) tap_(address, tx, rx, status);
  if (duration > 0) clock_.advance_to(clock_.now() + duration);
}

hal::I2cStatus SimI2cBus::transfer(std::uint8_t address, std::span<const std::uint8_t> tx,
                                   std::span<std::uint8_t> rx) {
  if (address > 0x7F) {
    finish(address, tx, {}, hal::I2cStatus::bus_error, 0);
    return hal::I2cStatus::bus_error;
  }
  Entry& entry = entries_[address];
  if (!shape_supported(tx.size(), rx.size())) {
    ++entry.stats.rejected;
    finish(address, tx, {}, hal::I2cStatus::unsupported, 0);
    return hal::I2cStatus::unsupported;
  }
  if (entry.hang_pending > 0) {
    std::this_thread::sleep_for(std::chrono::nanoseconds(std::exchange(entry.hang_pending, 0)));
  }
  if (clock_.now() < held_low_until_) {
    ++entry.stats.bus_errors;
    finish(address, tx, {}, hal::I2cStatus::bus_error, transfer_duration(0, 0));
    return hal::I2cStatus::bus_error;
  }
  if (entry.device == nullptr || entry.nacks_pending > 0 || clock_.now() < entry.absent_until) {
    if (entry.nacks_pending > 0) --entry.nacks_pending;
    ++entry.stats.nacks;
    finish(address, tx, {}, hal::I2cStatus::nack_address, transfer_duration(0, 0));
    return hal::I2cStatus::nack_address;
  }
  // The device handles the whole transaction at its start; the bus time passes afterwards,
  // which matches chips that latch their output registers while the interface is busy.
  const hal::I2cStatus status = entry.device->on_transfer(tx, rx, clock_.now());
  ++entry.stats.transactions;
  entry.stats.bytes_written += tx.size();
  entry.stats.bytes_read += rx.size();
  finish(address, tx, rx, status, transfer_duration(tx.size(), rx.size()));
  return status;
}

}  // namespace driftless::sim

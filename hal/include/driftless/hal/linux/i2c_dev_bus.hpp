#pragma once
// An I2C bus through Linux i2c-dev (/dev/i2c-N). At open, I2C_FUNCS decides the transfer path:
// I2C_RDWR (a write and a repeated-start read in one ioctl) where the adapter offers plain I2C,
// else SMBus I2C-block transfers of at most 32 bytes (i2c-stub, some SoC SMBus controllers).
// capabilities() reports which, so drivers chunk their reads to what the adapter can do.
#include <cstdint>
#include <memory>
#include <string>

#include "driftless/hal/i2c_bus.hpp"

namespace driftless::hal::linux_dev {

enum class I2cPath : std::uint8_t { i2c_rdwr, smbus_block };

// ENXIO/EREMOTEIO/ENODEV: nobody acknowledged the address; ETIMEDOUT: bus or adapter timeout;
// EOPNOTSUPP: the adapter cannot do that shape; anything else: bus error.
I2cStatus i2c_status_from_errno(int error_number);

class I2cDevBus final : public I2cBus {
 public:
  // `device` is a path to an i2c-dev node. On failure returns null and `error` says what to check.
  static std::unique_ptr<I2cDevBus> open(const std::string& device, std::string& error);
  ~I2cDevBus() override;
  I2cDevBus(const I2cDevBus&) = delete;
  I2cDevBus& operator=(const I2cDevBus&) = delete;

  I2cStatus transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  I2cCapabilities capabilities() const override;

  I2cPath path() const { return path_; }
  const std::string& device() const { return device_; }
  // One line for logs: device, adapter functionality and the transfer path chosen.
  std::string describe() const;
  // errno of the last failed transfer (0 if none failed): for diagnostics next to the status.
  int last_errno() const { return last_errno_; }

 private:
  I2cDevBus(int fd, std::string device, unsigned long functions, I2cPath path);
  I2cStatus transfer_rdwr(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx);
  I2cStatus transfer_smbus(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx);
  bool select_address(std::uint8_t address);
  I2cStatus fail();

  int fd_;
  std::string device_;
  unsigned long functions_;
  I2cPath path_;
  int selected_address_ = -1;
  int last_errno_ = 0;
};

}  // namespace driftless::hal::linux_dev

#include "driftless/hal/linux/i2c_dev_bus.hpp"

#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

namespace driftless::hal::linux_dev {
namespace {

// i2c-dev refuses I2C_RDWR messages longer than this (drivers/i2c/i2c-dev.c).
constexpr std::size_t kRdwrMaxMessageBytes = 8192;

std::string open_advice(int e, const std::string& device) {
  switch (e) {
    case ENOENT:
      return " (no such node: is I2C enabled? On a Raspberry Pi: 'sudo raspi-config' → Interface Options → I2C, or "
             "'dtparam=i2c_arm=on' in /boot/firmware/config.txt, then reboot; elsewhere 'sudo modprobe i2c-dev'. "
             "'ls /dev/i2c-*' and 'i2cdetect -l' list the buses)";
    case EACCES:
    case EPERM:
      return " (permission denied: add the user to the 'i2c' group with 'sudo usermod -aG i2c $USER' and log in "
             "again, or check the udev rule that gives " + device + " to group i2c)";
    case ENODEV:
    case ENXIO: return " (the adapter behind this node is gone: was a USB bridge unplugged?)";
    default: return "";
  }
}

}  // namespace

I2cStatus i2c_status_from_errno(int error_number) {
  switch (error_number) {
    case 0: return I2cStatus::ok;
    case ENXIO:      // the kernel's fault-code convention for an unacknowledged address
    case EREMOTEIO:  // what many controller drivers return for any NACK
    case ENODEV:     // i2c-stub and a few older drivers: no device answers there
      return I2cStatus::nack_address;
    case ETIMEDOUT: return I2cStatus::timeout;
    case EOPNOTSUPP: return I2cStatus::unsupported;
    default: return I2cStatus::bus_error;
  }
}

std::unique_ptr<I2cDevBus> I2cDevBus::open(const std::string& device, std::string& error) {
  const int fd = ::open(device.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    error = "cannot open I2C bus " + device + ": " + std::strerror(e) + open_advice(e, device);
    return nullptr;
  }
  unsigned long functions = 0;
  if (ioctl(fd, I2C_FUNCS, &functions) != 0) {
    error = device + " is not an i2c-dev node (I2C_FUNCS failed: " + std::strerror(errno) + ")";
    ::close(fd);
    return nullptr;
  }
  I2cPath path{};
  if ((functions & I2C_FUNC_I2C) != 0) {
    path = I2cPath::i2c_rdwr;
  } else if ((functions & I2C_FUNC_SMBUS_READ_I2C_BLOCK) != 0 && (functions & I2C_FUNC_SMBUS_WRITE_I2C_BLOCK) != 0 &&
             (functions & I2C_FUNC_SMBUS_BYTE_DATA) == I2C_FUNC_SMBUS_BYTE_DATA) {
    path = I2cPath::smbus_block;
  } else {
    char hex[32];
    std::snprintf(hex, sizeof hex, "0x%08lx", functions);
    error = "I2C adapter " + device + " offers neither plain I2C nor SMBus I2C-block transfers (functionality " +
            hex + "); the MPU6050 FIFO cannot be read through it";
    ::close(fd);
    return nullptr;
  }
  return std::unique_ptr<I2cDevBus>(new I2cDevBus(fd, device, functions, path));
}

I2cDevBus::I2cDevBus(int fd, std::string device, unsigned long functions, I2cPath path)
    : fd_(fd), device_(std::move(device)), functions_(functions), path_(path) {}

I2cDevBus::~I2cDevBus() { ::close(fd_); }

I2cCapabilities I2cDevBus::capabilities() const {
  if (path_ == I2cPath::i2c_rdwr) return {kRdwrMaxMessageBytes, kRdwrMaxMessageBytes, true};
  // One command byte plus an I2C block; the read half follows a repeated start after the command.
  return {I2C_SMBUS_BLOCK_MAX + 1, I2C_SMBUS_BLOCK_MAX, true};
}

std::string I2cDevBus::describe() const {
  char hex[32];
  std::snprintf(hex, sizeof hex, "0x%08lx", functions_);
  return device_ + " (functionality " + hex + ", " +
         (path_ == I2cPath::i2c_rdwr ? "I2C_RDWR combined transfers"
                                     : "SMBus I2C-block transfers of at most 32 bytes: adapter lacks I2C_FUNC_I2C") +
         ")";
}

I2cStatus I2cDevBus::fail() {
  last_errno_ = errno;
  return i2c_status_from_errno(last_errno_);
}

I2cStatus I2cDevBus::transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  if (address > 0x7F) return I2cStatus::unsupported;
  return path_ == I2cPath::i2c_rdwr ? transfer_rdwr(address, tx, rx) : transfer_smbus(address, tx, rx);
}

I2cStatus I2cDevBus::transfer_rdwr(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  if (tx.size() > kRdwrMaxMessageBytes || rx.size() > kRdwrMaxMessageBytes) return I2cStatus::unsupported;
  if (tx.empty() && rx.empty()) {
    // An address probe: zero-length messages upset some controllers, an SMBus quick write does not.
    if ((functions_ & I2C_FUNC_SMBUS_QUICK) == 0) return I2cStatus::unsupported;
    return transfer_smbus(address, tx, rx);
  }
  std::array<i2c_msg, 2> messages{};
  std::size_t count = 0;
  if (!tx.empty()) {
    // The kernel only reads from a write message's buffer; the cast drops const for its struct.
    messages[count++] = i2c_msg{address, 0, static_cast<__u16>(tx.size()), const_cast<std::uint8_t*>(tx.data())};
  }
  if (!rx.empty()) {
    messages[count++] = i2c_msg{address, I2C_M_RD, static_cast<__u16>(rx.size()), rx.data()};
  }
  i2c_rdwr_ioctl_data request{messages.data(), static_cast<__u32>(count)};
  if (ioctl(fd_, I2C_RDWR, &request) < 0) return fail();
  return I2cStatus::ok;
}

bool I2cDevBus::select_address(std::uint8_t address) {
  if (selected_address_ == address) return true;
  if (ioctl(fd_, I2C_SLAVE, static_cast<unsigned long>(address)) != 0) {
    selected_address_ = -1;
    return false;
  }
  selected_address_ = address;
  return true;
}

// The SMBus transfer that has the same bus shape as the requested one: [command] then a
// repeated-start read is "read byte/I2C block data", [command, data…] is "write byte/I2C block".
I2cStatus I2cDevBus::transfer_smbus(std::uint8_t address, std::span<const std::uint8_t> tx,
                                    std::span<std::uint8_t> rx) {
  if (!select_address(address)) return fail();
  i2c_smbus_data data{};
  i2c_smbus_ioctl_data request{};
  request.data = &data;
  if (tx.empty() && rx.empty()) {
    request.read_write = I2C_SMBUS_WRITE;
    request.size = I2C_SMBUS_QUICK;
    request.data = nullptr;
  } else if (tx.empty()) {
    if (rx.size() != 1) return I2cStatus::unsupported;
    request.read_write = I2C_SMBUS_READ;
    request.size = I2C_SMBUS_BYTE;
  } else if (!rx.empty()) {
    if (tx.size() != 1 || rx.size() > I2C_SMBUS_BLOCK_MAX) return I2cStatus::unsupported;
    request.read_write = I2C_SMBUS_READ;
    request.command = tx[0];
    if (rx.size() == 1) {
      request.size = I2C_SMBUS_BYTE_DATA;
    } else {
      request.size = I2C_SMBUS_I2C_BLOCK_DATA;
      data.block[0] = static_cast<__u8>(rx.size());
    }
  } else if (tx.size() == 1) {
    request.read_write = I2C_SMBUS_WRITE;
    request.command = tx[0];
    request.size = I2C_SMBUS_BYTE;
    request.data = nullptr;
  } else {
    if (tx.size() > I2C_SMBUS_BLOCK_MAX + 1) return I2cStatus::unsupported;
    request.read_write = I2C_SMBUS_WRITE;
    request.command = tx[0];
    if (tx.size() == 2) {
      request.size = I2C_SMBUS_BYTE_DATA;
      data.byte = tx[1];
    } else {
      request.size = I2C_SMBUS_I2C_BLOCK_DATA;
      data.block[0] = static_cast<__u8>(tx.size() - 1);
      std::memcpy(&data.block[1], tx.data() + 1, tx.size() - 1);
    }
  }
  if (ioctl(fd_, I2C_SMBUS, &request) < 0) return fail();
  if (request.read_write == I2C_SMBUS_READ) {
    if (request.size == I2C_SMBUS_I2C_BLOCK_DATA) {
      // The adapter says how many bytes it read; fewer than asked would be silent data loss.
      if (data.block[0] != rx.size()) {
        last_errno_ = EIO;
        return I2cStatus::bus_error;
      }
      std::memcpy(rx.data(), &data.block[1], rx.size());
    } else {
      rx[0] = data.byte;
    }
  }
  return I2cStatus::ok;
}

}  // namespace driftless::hal::linux_dev

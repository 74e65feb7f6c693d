#pragma once
// Finds the i2c-dev node for a bus given as a path ("/dev/i2c-1"), a number ("1") or an adapter
// name as the kernel shows it in /sys/bus/i2c/devices/i2c-N/name. Numbers move between boots
// when adapters probe in another order (a USB bridge plugged in first); names do not.
#include <string>
#include <vector>

namespace driftless::hal::linux_dev {

struct I2cAdapterInfo {
  int number;
  std::string name;
};

// The adapters listed under `sysfs_root`/bus/i2c/devices, sorted by number.
std::vector<I2cAdapterInfo> list_i2c_adapters(const std::string& sysfs_root = "/sys");

// Returns the device path ("/dev/i2c-N", under `dev_root`) or "" with `error` set. A name must
// match exactly one adapter (exactly, else as a prefix); ambiguity is an error that lists them.
std::string resolve_i2c_bus(const std::string& spec, std::string& error, const std::string& sysfs_root = "/sys",
                            const std::string& dev_root = "/dev");

}  // namespace driftless::hal::linux_dev

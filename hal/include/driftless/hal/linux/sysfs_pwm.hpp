#pragma once
// One PWM channel through the kernel's sysfs interface: /sys/class/pwm/pwmchipN/export makes
// pwmM/ appear with period, duty_cycle and enable (nanoseconds, "1"/"0"). The class root is a
// parameter so tests can lay the same tree out in a temporary directory.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "driftless/hal/clock.hpp"
#include "driftless/hal/pwm.hpp"

namespace driftless::hal::linux_dev {

struct PwmChipInfo {
  std::string entry;        // "pwmchip0"
  std::string device_name;  // basename of pwmchipN/device, e.g. "1f00098000.pwm"; "" if none
  int channels;             // npwm, -1 if unreadable
};

std::vector<PwmChipInfo> list_pwm_chips(const std::string& class_root = "/sys/class/pwm");

// The chip directory for "pwmchipN", "N" or a device name; "" with `error` set.
std::string resolve_pwm_chip(const std::string& chip, std::string& error,
                             const std::string& class_root = "/sys/class/pwm");

class SysfsPwm final : public PwmOutput {
 public:
  // Exports `channel` if needed and waits up to `export_timeout` for udev to make it usable.
  static std::unique_ptr<SysfsPwm> open(const std::string& chip, int channel, std::string& error,
                                        const std::string& class_root = "/sys/class/pwm",
                                        TimeNs export_timeout = 2 * kNsPerSecond);
  // Disables the output, and unexports the channel if this object exported it.
  ~SysfsPwm() override;
  SysfsPwm(const SysfsPwm&) = delete;
  SysfsPwm& operator=(const SysfsPwm&) = delete;

  PwmStatus set_period_ns(std::uint32_t period_ns) override;
  PwmStatus set_pulse_ns(std::uint32_t pulse_ns) override;
  PwmStatus set_enabled(bool enabled) override;
  // The duty cycle the kernel holds for the channel, read back after each write. sysfs shows no
  // finer hardware rounding, which is a few ns on SoC PWM blocks: far below a servo's deadband.
  std::uint32_t applied_pulse_ns() const override { return pulse_ns_; }

  const std::string& channel_path() const { return channel_dir_; }
  int last_errno() const { return last_errno_; }

 private:
  SysfsPwm(std::string chip_dir, int channel, bool exported_by_us, std::uint32_t period_ns, std::uint32_t pulse_ns);
  PwmStatus write_attribute(const char* name, std::uint64_t value);

  std::string chip_dir_;
  std::string channel_dir_;
  int channel_;
  bool exported_by_us_;
  std::uint32_t period_ns_;
  std::uint32_t pulse_ns_;
  int last_errno_ = 0;
};

}  // namespace driftless::hal::linux_dev

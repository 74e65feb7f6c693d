#include "driftless/hal/linux/sysfs_pwm.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <thread>

namespace driftless::hal::linux_dev {
namespace fs = std::filesystem;
namespace {

constexpr const char* kPermissionAdvice =
    " (permission denied: add the user to the 'gpio' group, whose udev rule on Raspberry Pi OS covers "
    "/sys/class/pwm, or add a udev rule that gives the pwmchip's export and pwm*/ files to the service's group)";

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::string s;
  std::getline(in, s);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::uint32_t read_u32(const fs::path& file) {
  const std::string s = read_text(file);
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  return end != s.c_str() && v <= 0xFFFFFFFFULL ? static_cast<std::uint32_t>(v) : 0U;
}

// Writes like 'echo', reporting errno: sysfs answers a bad value with EINVAL from write().
int write_text(const fs::path& file, const std::string& text) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) return errno;
  const ssize_t n = ::write(fd, text.data(), text.size());
  const int e = n < 0 ? errno : (static_cast<std::size_t>(n) == text.size() ? 0 : EIO);
  ::close(fd);
  return e;
}

bool usable(const fs::path& channel_dir) {
  return ::access((channel_dir / "period").c_str(), W_OK) == 0 &&
         ::access((channel_dir / "duty_cycle").c_str(), W_OK) == 0 &&
         ::access((channel_dir / "enable").c_str(), W_OK) == 0;
}

std::string chips_for_message(const std::vector<PwmChipInfo>& chips) {
  if (chips.empty()) return "none: is the PWM overlay enabled (Raspberry Pi: dtoverlay=pwm-2chan)?";
  std::string out;
  for (const auto& c : chips) {
    if (!out.empty()) out += ", ";
    out += c.entry;
    if (!c.device_name.empty()) out += " (" + c.device_name + ")";
    out += ", " + std::to_string(c.channels) + " channels";
  }
  return out;
}

}  // namespace

std::vector<PwmChipInfo> list_pwm_chips(const std::string& class_root) {
  std::vector<PwmChipInfo> chips;
  std::error_code ec;
  for (fs::directory_iterator it(class_root, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (entry.rfind("pwmchip", 0) != 0) continue;
    PwmChipInfo info{entry, "", -1};
    std::error_code link_ec;
    const fs::path device = fs::canonical(it->path() / "device", link_ec);
    if (!link_ec) info.device_name = device.filename().string();
    const std::string npwm = read_text(it->path() / "npwm");
    if (!npwm.empty()) info.channels = std::atoi(npwm.c_str());
    chips.push_back(info);
  }
  std::sort(chips.begin(), chips.end(), [](const auto& a, const auto& b) { return a.entry < b.entry; });
  return chips;
}

std::string resolve_pwm_chip(const std::string& chip, std::string& error, const std::string& class_root) {
  if (chip.empty()) {
    error = "pwm = \"sysfs\" needs [hardware] sysfs_pwm_chip (\"pwmchip0\" or its device name; 'ls /sys/class/pwm')";
    return "";
  }
  const auto chips = list_pwm_chips(class_root);
  const bool numeric = std::all_of(chip.begin(), chip.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  const std::string entry = numeric ? "pwmchip" + chip : chip;
  for (const auto& c : chips) {
    if (c.entry == entry || c.device_name == chip) return (fs::path(class_root) / c.entry).string();
  }
  error = "no PWM chip \"" + chip + "\" under " + class_root + " (chips present: " + chips_for_message(chips) + ")";
  return "";
}

std::unique_ptr<SysfsPwm> SysfsPwm::open(const std::string& chip, int channel, std::string& error,
                                         const std::string& class_root, TimeNs export_timeout) {
  const std::string chip_dir = resolve_pwm_chip(chip, error, class_root);
  if (chip_dir.empty()) return nullptr;
  const std::string npwm = read_text(fs::path(chip_dir) / "npwm");
  const int channels = npwm.empty() ? -1 : std::atoi(npwm.c_str());
  if (channel < 0 || (channels >= 0 && channel >= channels)) {
    error = "PWM channel " + std::to_string(channel) + " does not exist on " + chip_dir + " (it has " +
            std::to_string(channels) + " channels: 0.." + std::to_string(channels - 1) + ")";
    return nullptr;
  }
  const fs::path channel_dir = fs::path(chip_dir) / ("pwm" + std::to_string(channel));
  bool exported_by_us = false;
  std::error_code ec;
  if (!fs::exists(channel_dir, ec)) {
    const int e = write_text(fs::path(chip_dir) / "export", std::to_string(channel));
    if (e != 0 && e != EBUSY) {
      error = "cannot export PWM channel " + std::to_string(channel) + " of " + chip_dir + ": " + std::strerror(e) +
              (e == EACCES || e == EPERM ? kPermissionAdvice : "");
      return nullptr;
    }
    if (e == EBUSY && !fs::exists(channel_dir, ec)) {
      error = "PWM channel " + std::to_string(channel) + " of " + chip_dir +
              " is in use by a kernel driver (pwm-fan, backlight, an LED?): pick another channel or free it";
      return nullptr;
    }
    exported_by_us = e == 0;
  }
  // udev changes the new files' group a moment after they appear.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::nanoseconds(export_timeout);
  while (!usable(channel_dir)) {
    if (std::chrono::steady_clock::now() >= give_up) {
      error = "PWM channel " + channel_dir.string() + " did not become writable" +
              (fs::exists(channel_dir, ec) ? std::string(kPermissionAdvice)
                                           : std::string(" (it never appeared after writing to export)"));
      if (exported_by_us) write_text(fs::path(chip_dir) / "unexport", std::to_string(channel));
      return nullptr;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // A servo reads pulse width as position: an inverted channel would command the wrong angle.
  if (fs::exists(channel_dir / "polarity", ec) && read_text(channel_dir / "polarity") == "inversed") {
    write_text(channel_dir / "enable", "0");
    if (const int e = write_text(channel_dir / "polarity", "normal"); e != 0) {
      error = "PWM channel " + channel_dir.string() + " has inversed polarity and cannot be set to normal: " +
              std::strerror(e);
      return nullptr;
    }
  }
  return std::unique_ptr<SysfsPwm>(new SysfsPwm(chip_dir, channel, exported_by_us, read_u32(channel_dir / "period"),
                                                read_u32(channel_dir / "duty_cycle")));
}

SysfsPwm::SysfsPwm(std::string chip_dir, int channel, bool exported_by_us, std::uint32_t period_ns,
                   std::uint32_t pulse_ns)
    : chip_dir_(std::move(chip_dir)),
      channel_dir_((fs::path(chip_dir_) / ("pwm" + std::to_string(channel))).string()),
      channel_(channel),
      exported_by_us_(exported_by_us),
      period_ns_(period_ns),
      pulse_ns_(pulse_ns) {}

SysfsPwm::~SysfsPwm() {
  write_text(fs::path(channel_dir_) / "enable", "0");
  if (exported_by_us_) write_text(fs::path(chip_dir_) / "unexport", std::to_string(channel_));
}

PwmStatus SysfsPwm::write_attribute(const char* name, std::uint64_t value) {
  last_errno_ = write_text(fs::path(channel_dir_) / name, std::to_string(value));
  if (last_errno_ == 0) return PwmStatus::ok;
  return last_errno_ == EINVAL || last_errno_ == ERANGE ? PwmStatus::out_of_range : PwmStatus::io_error;
}

PwmStatus SysfsPwm::set_period_ns(std::uint32_t period_ns) {
  if (period_ns == 0) return PwmStatus::out_of_range;
  // The kernel refuses a period shorter than the duty cycle already set: shrink the pulse first.
  if (pulse_ns_ > period_ns) {
    if (const PwmStatus s = write_attribute("duty_cycle", 0); s != PwmStatus::ok) return s;
    pulse_ns_ = 0;
  }
  const PwmStatus s = write_attribute("period", period_ns);
  if (s == PwmStatus::ok) period_ns_ = period_ns;
  return s;
}

PwmStatus SysfsPwm::set_pulse_ns(std::uint32_t pulse_ns) {
  if (period_ns_ == 0 || pulse_ns > period_ns_) return PwmStatus::out_of_range;
  const PwmStatus s = write_attribute("duty_cycle", pulse_ns);
  if (s == PwmStatus::ok) pulse_ns_ = read_u32(fs::path(channel_dir_) / "duty_cycle");
  return s;
}

PwmStatus SysfsPwm::set_enabled(bool enabled) {
  if (enabled && period_ns_ == 0) return PwmStatus::out_of_range;
  return write_attribute("enable", enabled ? 1 : 0);
}

}  // namespace driftless::hal::linux_dev

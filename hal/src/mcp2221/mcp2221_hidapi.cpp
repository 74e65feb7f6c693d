// The MCP2221A through hidapi's hidraw backend: enumeration by VID:PID and serial number, and
// 64-byte reports (hidapi wants a leading report number, 0: the bridge uses none).
#include <hidapi/hidapi.h>

#include <cerrno>
#include <cstring>
#include <cwchar>
#include <vector>

#include "driftless/hal/mcp2221/mcp2221_bus.hpp"

namespace driftless::hal::mcp2221 {
namespace {

std::string narrow(const wchar_t* text) {
  std::string out;
  if (text == nullptr) return out;
  for (; *text != L'\0'; ++text) out += *text < 0x80 ? static_cast<char>(*text) : '?';
  return out;
}

class HidapiTransport final : public ReportTransport {
 public:
  explicit HidapiTransport(hid_device* device) : device_(device) {}
  ~HidapiTransport() override { hid_close(device_); }
  HidapiTransport(const HidapiTransport&) = delete;
  HidapiTransport& operator=(const HidapiTransport&) = delete;

  bool send(const Report& report) override {
    std::array<unsigned char, kReportBytes + 1> buffer{};
    std::copy(report.begin(), report.end(), buffer.begin() + 1);
    return hid_write(device_, buffer.data(), buffer.size()) == static_cast<int>(buffer.size());
  }

  int receive(Report& report, int timeout_ms) override {
    const int n = hid_read_timeout(device_, report.data(), report.size(), timeout_ms);
    if (n < 0) return -1;
    if (n == 0) return 0;
    if (static_cast<std::size_t>(n) < report.size()) std::fill(report.begin() + n, report.end(), std::uint8_t{0});
    return 1;
  }

 private:
  hid_device* device_;
};

struct Candidate {
  std::string path;
  std::string serial;
  std::string product;
};

std::vector<Candidate> enumerate() {
  std::vector<Candidate> found;
  hid_device_info* list = hid_enumerate(kVendorId, kProductId);
  for (hid_device_info* d = list; d != nullptr; d = d->next) {
    found.push_back({d->path != nullptr ? d->path : "", narrow(d->serial_number), narrow(d->product_string)});
  }
  hid_free_enumeration(list);
  return found;
}

constexpr const char* kUdevAdvice =
    "add a udev rule, e.g. /etc/udev/rules.d/60-mcp2221.rules containing\n"
    "  SUBSYSTEM==\"hidraw\", ATTRS{idVendor}==\"04d8\", ATTRS{idProduct}==\"00dd\", MODE=\"0660\", GROUP=\"plugdev\"\n"
    "then 'sudo udevadm control --reload && sudo udevadm trigger', make sure the user is in group 'plugdev', "
    "and replug the bridge";

}  // namespace

std::unique_ptr<Mcp2221Bus> Mcp2221Bus::open(const std::string& serial, const Mcp2221Options& options,
                                             std::string& error) {
  if (hid_init() != 0) {
    error = "hidapi could not initialise";
    return nullptr;
  }
  const auto candidates = enumerate();
  std::vector<Candidate> chosen;
  for (const auto& c : candidates) {
    if (serial.empty() || c.serial == serial) chosen.push_back(c);
  }
  if (chosen.empty()) {
    if (candidates.empty()) {
      error = "no MCP2221A (USB 04d8:00dd) found: is it plugged in ('lsusb -d 04d8:00dd')? If lsusb shows it, the "
              "kernel's hid_mcp2221 driver may have claimed it: it then appears as an I2C adapter named \"MCP2221 "
              "usb-i2c bridge\" that --hal linux can use, or unbind/blacklist hid_mcp2221 for --hal mcp2221. If no "
              "hidraw node is readable, " +
              std::string(kUdevAdvice);
    } else {
      error = "no MCP2221A with serial number \"" + serial + "\" (present:";
      for (const auto& c : candidates) error += " \"" + c.serial + "\"";
      error += "); set [hardware] mcp2221_serial to one of them";
    }
    return nullptr;
  }
  if (chosen.size() > 1) {
    error = "several MCP2221A bridges are present (serial numbers:";
    for (const auto& c : chosen) error += " \"" + c.serial + "\"";
    error += "); set [hardware] mcp2221_serial to the one wired to the unit";
    return nullptr;
  }
  errno = 0;
  hid_device* device = hid_open_path(chosen.front().path.c_str());
  if (device == nullptr) {
    const int e = errno;
    error = "cannot open the MCP2221A at " + chosen.front().path + ": " +
            (e != 0 ? std::string(std::strerror(e)) : narrow(hid_error(nullptr)));
    if (e == EACCES || e == EPERM || e == 0) error += "; " + std::string(kUdevAdvice);
    return nullptr;
  }
  std::string description = "MCP2221A " + chosen.front().path;
  if (!chosen.front().serial.empty()) description += " serial " + chosen.front().serial;
  return attach(std::make_unique<HidapiTransport>(device), options, std::move(description), error);
}

}  // namespace driftless::hal::mcp2221

#include "driftless/hal/linux/i2c_adapter_lookup.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace driftless::hal::linux_dev {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

std::string read_first_line(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())) != 0) line.pop_back();
  return line;
}

std::string list_for_message(const std::vector<I2cAdapterInfo>& adapters) {
  if (adapters.empty()) return "none";
  std::string out;
  for (const auto& a : adapters) {
    if (!out.empty()) out += ", ";
    out += "i2c-" + std::to_string(a.number) + " \"" + a.name + "\"";
  }
  return out;
}

}  // namespace

std::vector<I2cAdapterInfo> list_i2c_adapters(const std::string& sysfs_root) {
  std::vector<I2cAdapterInfo> adapters;
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::path(sysfs_root) / "bus/i2c/devices";
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    // Client devices ("1-0068") sit beside the adapters; only "i2c-N" entries are buses.
    if (entry.rfind("i2c-", 0) != 0 || !all_digits(entry.substr(4))) continue;
    adapters.push_back({std::stoi(entry.substr(4)), read_first_line(it->path() / "name")});
  }
  std::sort(adapters.begin(), adapters.end(), [](const auto& a, const auto& b) { return a.number < b.number; });
  return adapters;
}

std::string resolve_i2c_bus(const std::string& spec, std::string& error, const std::string& sysfs_root,
                            const std::string& dev_root) {
  if (spec.empty()) {
    error = "no I2C bus configured: set [hardware] i2c_bus to a number (\"1\"), a path (\"/dev/i2c-1\") or an "
            "adapter name (see 'i2cdetect -l')";
    return "";
  }
  if (spec.front() == '/') return spec;
  if (all_digits(spec)) return dev_root + "/i2c-" + spec;

  const auto adapters = list_i2c_adapters(sysfs_root);
  std::vector<I2cAdapterInfo> matches;
  for (const auto& a : adapters) {
    if (a.name == spec) matches.push_back(a);
  }
  if (matches.empty()) {
    for (const auto& a : adapters) {
      if (a.name.rfind(spec, 0) == 0) matches.push_back(a);
    }
  }
  if (matches.size() == 1) return dev_root + "/i2c-" + std::to_string(matches.front().number);
  if (matches.empty()) {
    error = "no I2C adapter is named \"" + spec + "\" (adapters present: " + list_for_message(adapters) +
            "); is the bus enabled (Raspberry Pi: dtparam=i2c_arm=on) and, for a USB bridge, plugged in?";
  } else {
    error = "I2C adapter name \"" + spec + "\" is ambiguous (" + list_for_message(matches) +
            "); give the full name or the bus number";
  }
  return "";
}

}  // namespace driftless::hal::linux_dev

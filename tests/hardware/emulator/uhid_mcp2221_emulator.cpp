// driftless-mcp2221-emulator: an MCP2221A on /dev/uhid. The kernel enumerates it as a HID
// device with the bridge's VID:PID and a hidraw node, so hidapi (and the firmware's
// --hal mcp2221 backend) talk to it exactly as to the USB part; behind it sits the simulated
// unit's I2C bus with two MPU6050s (0x68, 0x69) and a PCA9685 (0x40), whose simulated time
// follows CLOCK_MONOTONIC. A test tool, not firmware.
//
//   driftless-mcp2221-emulator [--serial S] [--seed N] [--ready-file PATH]
// Runs until SIGTERM/SIGINT; prints its counters on exit.
#include <fcntl.h>
#include <linux/uhid.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>

#include "driftless/sim_hal/sim_unit.hpp"
#include "mcp2221_chip_model.hpp"

namespace {

using driftless::hal::mcp2221::Report;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

// Vendor page, 64-byte input and output reports without report IDs, as the real bridge has.
constexpr unsigned char kReportDescriptor[] = {
    0x06, 0x00, 0xFF,  // Usage Page (Vendor 0xFF00)
    0x09, 0x01,        // Usage (1)
    0xA1, 0x01,        // Collection (Application)
    0x19, 0x01, 0x29, 0x40,  //   Usage Minimum 1, Maximum 64
    0x15, 0x00, 0x26, 0xFF, 0x00,  //   Logical 0..255
    0x75, 0x08, 0x95, 0x40,  //   8 bits x 64
    0x81, 0x02,        //   Input (Data, Var, Abs)
    0x19, 0x01, 0x29, 0x40,
    0x91, 0x02,        //   Output (Data, Var, Abs)
    0xC0,              // End Collection
};

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

bool send_event(int fd, const uhid_event& ev) {
  return ::write(fd, &ev, sizeof ev) == static_cast<ssize_t>(sizeof ev);
}

bool create_device(int fd, const std::string& serial) {
  uhid_event ev{};
  ev.type = UHID_CREATE2;
  std::snprintf(reinterpret_cast<char*>(ev.u.create2.name), sizeof ev.u.create2.name, "%s",
                "Microchip Technology Inc. MCP2221 USB-I2C/UART Combo (driftless emulator)");
  std::snprintf(reinterpret_cast<char*>(ev.u.create2.phys), sizeof ev.u.create2.phys, "%s", "driftless-emulator/input2");
  std::snprintf(reinterpret_cast<char*>(ev.u.create2.uniq), sizeof ev.u.create2.uniq, "%s", serial.c_str());
  ev.u.create2.rd_size = sizeof kReportDescriptor;
  std::memcpy(ev.u.create2.rd_data, kReportDescriptor, sizeof kReportDescriptor);
  ev.u.create2.bus = 0x03;  // BUS_USB
  ev.u.create2.vendor = driftless::hal::mcp2221::kVendorId;
  ev.u.create2.product = driftless::hal::mcp2221::kProductId;
  ev.u.create2.version = 0x0100;
  return send_event(fd, ev);
}

}  // namespace

int main(int argc, char** argv) {
  std::string serial = "DLEMU0001";
  std::string ready_file;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--serial") serial = argv[i + 1];
    else if (key == "--seed") seed = std::stoull(argv[i + 1]);
    else if (key == "--ready-file") ready_file = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: %s [--serial S] [--seed N] [--ready-file PATH]\n", argv[0]);
      return 2;
    }
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);

  const int fd = ::open("/dev/uhid", O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    std::fprintf(stderr, "mcp2221-emulator: cannot open /dev/uhid: %s (load the uhid module; needs root)\n",
                 std::strerror(errno));
    return 1;
  }

  driftless::sim::SimUnitConfig config;
  // The bridge reads up to 65535 bytes per transaction; the bus behind it must not cap that.
  config.bus.capabilities = driftless::hal::I2cCapabilities{65535, 65535, true};
  driftless::sim::SimUnit unit(config, seed);
  driftless::test::Mcp2221ChipModel chip(unit.i2c());
  const std::int64_t start = monotonic_ns();
  chip.set_before_transfer([&] {
    const std::int64_t wall = monotonic_ns() - start;
    if (wall > unit.virtual_clock().now()) unit.virtual_clock().advance_to(wall);
  });

  if (!create_device(fd, serial)) {
    std::fprintf(stderr, "mcp2221-emulator: UHID_CREATE2 failed: %s\n", std::strerror(errno));
    return 1;
  }
  std::uint64_t reports = 0;
  int exit_code = 0;
  while (!g_stop) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 200);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    uhid_event ev{};
    const ssize_t n = ::read(fd, &ev, sizeof ev);
    if (n <= 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      std::fprintf(stderr, "mcp2221-emulator: read /dev/uhid: %s\n", std::strerror(errno));
      exit_code = 1;
      break;
    }
    if (ev.type == UHID_START && !ready_file.empty()) {
      std::ofstream(ready_file) << "ready\n";
    } else if (ev.type == UHID_OUTPUT) {
      // hidraw hands output reports over with the report number first (0: no numbered reports).
      const std::uint8_t* data = ev.u.output.data;
      std::size_t size = ev.u.output.size;
      if (size == Report{}.size() + 1 && data[0] == 0) {
        ++data;
        --size;
      }
      Report command{};
      std::memcpy(command.data(), data, std::min(size, command.size()));
      const auto response = chip.handle(command);
      ++reports;
      if (response) {
        uhid_event in{};
        in.type = UHID_INPUT2;
        in.u.input2.size = static_cast<__u16>(response->size());
        std::memcpy(in.u.input2.data, response->data(), response->size());
        if (!send_event(fd, in)) {
          std::fprintf(stderr, "mcp2221-emulator: UHID_INPUT2 failed: %s\n", std::strerror(errno));
        }
      }
    } else if (ev.type == UHID_GET_REPORT || ev.type == UHID_SET_REPORT) {
      uhid_event reply{};
      reply.type = ev.type == UHID_GET_REPORT ? UHID_GET_REPORT_REPLY : UHID_SET_REPORT_REPLY;
      reply.u.get_report_reply.id = ev.u.get_report.id;
      reply.u.get_report_reply.err = EIO;
      send_event(fd, reply);
    }
  }
  uhid_event destroy{};
  destroy.type = UHID_DESTROY;
  send_event(fd, destroy);
  ::close(fd);
  const auto& s = chip.stats();
  std::printf("mcp2221-emulator: %llu reports, %llu bus transactions, %llu cancels, largest read %llu bytes\n",
              static_cast<unsigned long long>(reports), static_cast<unsigned long long>(s.bus_transactions),
              static_cast<unsigned long long>(s.cancels), static_cast<unsigned long long>(s.largest_read));
  return exit_code;
}

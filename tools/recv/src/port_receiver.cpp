#include "port_receiver.hpp"

#include <array>
#include <chrono>
#include <thread>

#include "driftless/hal/posix/serial_port.hpp"
#include "stop_signal.hpp"

namespace driftless::recv {
namespace {

std::uint64_t unix_time_us() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(now).count());
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

}  // namespace

PortResult receive_from_port(const PortOptions& options, RunRecorder& recorder, ReceptionView& view, SignatureGate& gate,
                             CommandSender& commands) {
  PortResult result;
  std::string error;
  const auto port = hal::posix::SerialPort::open_device(options.device, options.baud, error);
  if (!port) {
    result.error = error;
    return result;
  }
  install_stop_handlers();

  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  Clock::time_point last_byte = start;
  mav::Parser parser;
  if (gate.key()) parser.set_signing_key(*gate.key());
  const auto deliver = [&](const mav::Frame& frame) {
    const bool admitted = gate.admit(frame);
    commands.on_frame(frame, admitted);
    if (admitted) recorder.on_frame(frame, unix_time_us());
  };
  std::array<std::uint8_t, 4096> buffer{};
  bool any_byte = false;
  while (true) {
    if (const auto stop = stop_requested()) {
      result.end_reason = *stop;
      break;
    }
    const Clock::time_point now = Clock::now();
    if (options.duration_s > 0.0 && now - start >= std::chrono::duration<double>(options.duration_s)) {
      result.end_reason = "--duration " + seconds_text(options.duration_s) + " reached";
      break;
    }
    if (options.idle_timeout_s > 0.0 && now - last_byte >= std::chrono::duration<double>(options.idle_timeout_s)) {
      result.end_reason = any_byte ? "the sender went quiet for " + seconds_text(options.idle_timeout_s)
                                   : "nothing received for " + seconds_text(options.idle_timeout_s) +
                                         " (is the unit running, and is the baud rate right?)";
      break;
    }
    // A write the port did not take whole is tried again by the sender after its answer wait.
    const hal::StreamResult::Status sent = commands.poll(*port, now);
    if (sent == hal::StreamResult::Status::closed) {
      result.end_reason = "the port closed (the other side hung up)";
      break;
    }
    if (sent == hal::StreamResult::Status::error) {
      result.error = options.device + ": a command could not be written to the port";
      break;
    }
    const hal::StreamResult r = port->read(buffer);
    if (r.status == hal::StreamResult::Status::ok && r.bytes > 0) {
      any_byte = true;
      last_byte = now;
      parser.feed(std::span<const std::uint8_t>(buffer.data(), r.bytes), deliver);
      view.update(parser.stats(), recorder.rows());
    } else if (r.status == hal::StreamResult::Status::closed) {
      result.end_reason = "the port closed (the other side hung up)";
      break;
    } else if (r.status == hal::StreamResult::Status::error) {
      result.error = options.device + ": read error";
      break;
    } else {
      // Non-blocking port without a readiness hook: a short sleep keeps the CPU idle while a
      // 921600-baud stream (92 bytes/ms) still fits the 4 KiB buffer between reads.
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      view.update(parser.stats(), recorder.rows());
    }
  }
  parser.finish(deliver);
  result.stats = parser.stats();
  return result;
}

}  // namespace driftless::recv

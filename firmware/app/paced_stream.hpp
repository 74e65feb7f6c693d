#pragma once
// The simulated unit runs far faster than real time, so a reader on the other end of a pty
// cannot keep up with an unpaced writer. This stream makes the simulation wait for the reader
// (up to a wall-clock timeout) instead of dropping frames. A real unit never waits: there the
// loop writes what the port takes and counts what it had to drop.
// Once a wait times out (nobody reads, or the reader stopped) the stream stops waiting and
// behaves as a real unit's port, until the port takes a whole write again: waiting 5 s on every
// write to an absent reader made a 5 s run take 9 minutes and SIGTERM take minutes to act.
#include "driftless/hal/posix/serial_port.hpp"

namespace driftless::app {

class PacedStream final : public hal::ByteStream {
 public:
  PacedStream(hal::posix::SerialPort& port, int timeout_ms) : port_(port), timeout_ms_(timeout_ms) {}
  hal::StreamResult write(std::span<const std::uint8_t> bytes) override;
  hal::StreamResult read(std::span<std::uint8_t> buffer) override { return port_.read(buffer); }
  std::uint64_t stalls() const { return stalls_; }
  bool reader_absent() const { return reader_absent_; }

 private:
  hal::posix::SerialPort& port_;
  int timeout_ms_;
  std::uint64_t stalls_ = 0;  // times the reader did not drain the port within the timeout
  bool reader_absent_ = false;
};

}  // namespace driftless::app

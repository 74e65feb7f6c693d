#include "paced_stream.hpp"

namespace driftless::app {

hal::StreamResult PacedStream::write(std::span<const std::uint8_t> bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const hal::StreamResult r = port_.write(bytes.subspan(written));
    if (r.status == hal::StreamResult::Status::ok) {
      written += r.bytes;
      continue;
    }
    if (r.status != hal::StreamResult::Status::would_block) return {r.status, written};
    if (reader_absent_) return {hal::StreamResult::Status::ok, written};  // the caller queues or drops and counts
    if (!port_.wait_writable(timeout_ms_)) {
      ++stalls_;
      reader_absent_ = true;
      break;  // the caller keeps the rest queued (or drops and counts it when its queue fills)
    }
  }
  if (written == bytes.size()) reader_absent_ = false;  // the reader drains the port again
  return {hal::StreamResult::Status::ok, written};
}

}  // namespace driftless::app

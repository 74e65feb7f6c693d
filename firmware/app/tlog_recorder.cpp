#include "tlog_recorder.hpp"

namespace driftless::app {

TlogRecorder::TlogRecorder(const std::string& path, std::function<std::uint64_t()> timestamp_us)
    : out_(path, std::ios::binary | std::ios::trunc), sync_(path), writer_(out_), timestamp_us_(std::move(timestamp_us)), ok_(out_.good()) {}

void TlogRecorder::on_frame(std::span<const std::uint8_t> frame) {
  if (ok_ && !writer_.write(timestamp_us_(), frame)) ok_ = false;
  sync_.after_write(out_);
}

bool TlogRecorder::close() {
  sync_.sync_now(out_);
  ok_ = ok_ && out_.good();
  out_.close();
  return ok_;
}

}  // namespace driftless::app

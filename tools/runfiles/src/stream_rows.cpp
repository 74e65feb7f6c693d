#include "driftless/runfiles/stream_rows.hpp"

#include <utility>

#include "driftless/runfiles/mavlink_rows.hpp"

namespace driftless::run {

void StreamRows::flush_pending() {
  if (!pending_) return;
  std::uint16_t flags = 0;
  if (latest_status_) {
    flags = latest_status_->output_flags;
    ++counts_.corrected_flags_from_status;
  } else {
    ++counts_.corrected_without_flags;
  }
  sink_.corrected(corrected_row(*pending_, flags));
  pending_.reset();
}

void StreamRows::on_frame(const mav::Frame& frame) {
  ++counts_.frames_by_message[frame.message_id];
  if (const auto imu = mav::decode<mav::msg::HighresImu>(frame)) {
    flush_pending();
    pending_ = *imu;
    latest_sample_usec_ = imu->time_usec;
  } else if (const auto raw = mav::decode<mav::msg::DriftlessRawSample>(frame)) {
    if (pending_ && pending_->time_usec == raw->time_usec) {
      sink_.corrected(corrected_row(*pending_, raw->output_flags));
      pending_.reset();
    } else if (pending_ && raw->time_usec > pending_->time_usec) {
      flush_pending();
    }
    if (last_sample_seq_ && raw->sample_seq > *last_sample_seq_ + 1) {
      counts_.raw_sequence_gaps += raw->sample_seq - *last_sample_seq_ - 1;
    }
    if (!counts_.first_sample_seq) counts_.first_sample_seq = raw->sample_seq;
    last_sample_seq_ = raw->sample_seq;
    counts_.last_sample_seq = raw->sample_seq;
    counts_.last_sample_t_s = seconds_from_usec(raw->time_usec);
    latest_sample_usec_ = raw->time_usec;
    sink_.raw(raw_row(*raw));
  } else if (const auto bias = mav::decode<mav::msg::DriftlessBias>(frame)) {
    latest_bias_ = bias_row(*bias);
    sink_.bias(*latest_bias_);
  } else if (const auto status = mav::decode<mav::msg::DriftlessStatus>(frame)) {
    latest_status_ = *status;
    counts_.unit_tx_frames_dropped = status->tx_frames_dropped;
    counts_.unit_status = *status;
    if (status->starts > 0) {
      counts_.unit_starts = status->starts;
      counts_.unit_unclean_starts = status->unclean_starts;
    }
    sink_.status(status_row(*status));
  } else if (const auto text = mav::decode<mav::msg::Statustext>(frame)) {
    texts_.add(*text, [&](const mav::StatusText& t) { note_message(t); });
  }
}

void StreamRows::note_message(const mav::StatusText& text) {
  sink_.message(text);
  // Kept to be printed: a control character (an escape sequence a damaged or hostile stream could
  // send to the terminal) becomes '?'.
  std::string printable(text.text);
  for (char& c : printable) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  }
  for (UnitMessage& m : counts_.unit_messages) {
    if (m.text == printable && m.severity == text.severity && m.complete == text.complete) {
      ++m.times;
      return;
    }
  }
  if (counts_.unit_messages.size() >= StreamRowCounts::kMaxDistinctUnitMessages) {
    ++counts_.unit_messages_not_kept;
    return;
  }
  counts_.unit_messages.push_back(UnitMessage{text.severity, std::move(printable), text.complete, 1});
}

void StreamRows::finish() {
  flush_pending();
  texts_.finish([&](const mav::StatusText& t) { note_message(t); });
}

}  // namespace driftless::run

#include "driftless/mavlink/parser.hpp"

#include <algorithm>

#include "driftless/mavlink/crc.hpp"

namespace driftless::mav {
namespace {

bool is_start_byte(std::uint8_t byte) { return byte == magic_v2 || byte == magic_v1; }

}  // namespace

void Parser::push_byte(std::uint8_t byte) {
  // extract() always leaves room for one more byte; this guard only keeps a broken invariant from
  // writing out of bounds.
  if (size_ == buffer_.size()) drop_front(1);
  buffer_[size_++] = byte;
}

void Parser::drop_front(std::size_t count) {
  count = std::min(count, size_);
  const std::size_t unverified = std::min(count, unverified_bytes_);
  unverified_bytes_ -= unverified;
  stats_.bytes_dropped += count - unverified;
  std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(count),
            buffer_.begin() + static_cast<std::ptrdiff_t>(size_), buffer_.begin());
  size_ -= count;
}

void Parser::consume_front(std::size_t count) {
  unverified_bytes_ -= std::min(count, unverified_bytes_);
  std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(count),
            buffer_.begin() + static_cast<std::ptrdiff_t>(size_), buffer_.begin());
  size_ -= count;
}

void Parser::reject_candidate(std::uint64_t& error_counter) {
  // A candidate inside bytes already accounted for (an unknown frame, a signature) is only part of
  // them, not a frame that arrived damaged.
  if (unverified_bytes_ == 0) ++error_counter;
  drop_front(1);
}

bool Parser::extract(Frame& out) {
  while (size_ > 0) {
    if (!is_start_byte(buffer_[0])) {
      const auto* start = std::find_if(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(size_),
                                       is_start_byte);
      drop_front(static_cast<std::size_t>(start - buffer_.begin()));
      continue;
    }
    const bool v2 = buffer_[0] == magic_v2;
    const std::size_t header_length = v2 ? header_length_v2 : header_length_v1;
    if (size_ < header_length) {
      if (!end_of_stream_) return false;
      drop_front(1);  // a header cut off by the end of the stream
      continue;
    }
    const std::uint8_t incompat_flags = v2 ? buffer_[2] : 0;
    if ((incompat_flags & static_cast<std::uint8_t>(~known_incompat_flags)) != 0) {
      reject_candidate(stats_.incompatible_frames);  // the spec requires dropping these; it may also be garbage
      continue;
    }
    const std::size_t payload_length = buffer_[1];
    const std::uint32_t message_id =
        v2 ? static_cast<std::uint32_t>(buffer_[7] | (buffer_[8] << 8) | (buffer_[9] << 16)) : buffer_[5];
    const MessageInfo* info = find_message(messages_, message_id);
    // Decided from the header alone, so resync starts early. A MAVLink 2 sender never truncates
    // the first payload byte, so a zero length is no frame either.
    if (info != nullptr && (payload_length > info->max_payload_length || (v2 && payload_length == 0))) {
      reject_candidate(stats_.length_errors);
      continue;
    }
    const bool is_signed = (incompat_flags & incompat_flag_signed) != 0;
    const std::size_t crc_offset = header_length + payload_length;
    const std::size_t checked_length = crc_offset + checksum_length;  // what the CRC vouches for
    const std::size_t total = checked_length + (is_signed ? signature_length : 0);

    if (info == nullptr) {
      // Unknown id: judge plausibility by what follows the declared end.
      if (size_ < total + 1 && !end_of_stream_) return false;
      const bool plausible = size_ > total ? is_start_byte(buffer_[total]) : size_ == total;
      if (plausible) {
        if (v2) {
          ++stats_.unknown_messages;
          stats_.last_unknown_message_id = message_id;
          stats_.last_unknown_system_id = buffer_[5];
          stats_.last_unknown_component_id = buffer_[6];
        } else {
          ++stats_.v1_frames;
        }
        unverified_bytes_ = std::max(unverified_bytes_, total);
      }
      drop_front(1);
      continue;
    }

    if (size_ < checked_length) {
      if (!end_of_stream_) return false;
      drop_front(1);  // truncated by the end of the stream
      continue;
    }
    Crc16Mcrf4xx crc;
    crc.add(std::span<const std::uint8_t>(buffer_).subspan(1, crc_offset - 1));
    crc.add(info->crc_extra);
    const auto received = static_cast<std::uint16_t>(buffer_[crc_offset] | (buffer_[crc_offset + 1] << 8));
    if (crc.value() != received) {
      reject_candidate(stats_.crc_errors);
      continue;
    }
    if (!v2) {
      ++stats_.v1_frames;
      consume_front(checked_length);
      continue;
    }
    const bool verify = is_signed && has_key_;
    SignatureTrailer trailer;
    if (verify) {
      if (size_ < total) {
        if (!end_of_stream_) return false;
        drop_front(1);  // its signature cut off by the end of the stream
        continue;
      }
      trailer = read_trailer(std::span<const std::uint8_t>(buffer_).subspan(checked_length).first<signature_length>());
      const SignatureValue expected = compute_signature(
          key_, std::span<const std::uint8_t>(buffer_).first(checked_length), trailer.link_id, trailer.timestamp);
      if (expected != trailer.value) {
        reject_candidate(stats_.signature_errors);
        continue;
      }
    }

    out.incompat_flags = incompat_flags;
    out.compat_flags = buffer_[3];
    out.sequence = buffer_[4];
    out.system_id = buffer_[5];
    out.component_id = buffer_[6];
    out.message_id = message_id;
    out.payload_length = static_cast<std::uint8_t>(payload_length);
    out.payload.fill(0);  // zero-extension of a truncated payload
    std::copy_n(buffer_.begin() + static_cast<std::ptrdiff_t>(header_length), payload_length, out.payload.begin());
    out.signature_verified = verify;
    out.signing_link_id = verify ? trailer.link_id : 0;
    out.signing_timestamp = verify ? trailer.timestamp : 0;
    out.signature = verify ? trailer.value : SignatureValue{};
    consume_front(verify ? total : checked_length);
    // An unverified signature may as well be the next frame (a sender that sets the flag and sends
    // none, or noise whose CRC matched by chance): it is searched like any byte, only not counted
    // as dropped.
    if (is_signed && !verify) unverified_bytes_ = std::max(unverified_bytes_, signature_length);
    ++stats_.frames_ok;
    if (is_signed) ++stats_.signed_frames;
    track_sequence(out);
    return true;
  }
  return false;
}

void Parser::track_sequence(const Frame& frame) {
  for (std::size_t i = 0; i < source_count_; ++i) {
    SourceSequence& source = sources_[i];
    if (source.system_id != frame.system_id || source.component_id != frame.component_id) continue;
    const auto missing = static_cast<std::uint8_t>(frame.sequence - source.last_sequence - 1);
    source.lost += missing;
    stats_.sequence_gaps += missing;
    source.last_sequence = frame.sequence;
    ++source.frames;
    return;
  }
  if (source_count_ == sources_.size()) {
    ++stats_.untracked_source_frames;
    return;
  }
  sources_[source_count_++] = SourceSequence{frame.system_id, frame.component_id, frame.sequence, 1, 0};
}

}  // namespace driftless::mav

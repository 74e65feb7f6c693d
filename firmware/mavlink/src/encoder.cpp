#include "driftless/mavlink/encoder.hpp"

#include <algorithm>

#include "driftless/mavlink/crc.hpp"

namespace driftless::mav {

std::size_t truncated_length(std::span<const std::uint8_t> payload) {
  std::size_t length = payload.size();
  while (length > 1 && payload[length - 1] == 0) --length;
  return length;
}

std::size_t Encoder::encode_payload(const MessageInfo& info, std::span<const std::uint8_t> payload,
                                    std::span<std::uint8_t> out) {
  if (payload.size() > info.max_payload_length || payload.empty()) {
    ++frames_refused_;
    return 0;
  }
  const std::size_t length = truncated_length(payload);
  const std::size_t total = frame_length_v2(length, signing_);
  if (out.size() < total) {
    ++frames_refused_;
    return 0;
  }
  out[0] = magic_v2;
  out[1] = static_cast<std::uint8_t>(length);
  out[2] = signing_ ? incompat_flag_signed : 0;
  out[3] = 0;  // compat flags
  out[4] = sequence_;
  out[5] = system_id_;
  out[6] = component_id_;
  out[7] = static_cast<std::uint8_t>(info.id & 0xFF);
  out[8] = static_cast<std::uint8_t>((info.id >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((info.id >> 16) & 0xFF);
  std::copy_n(payload.begin(), length, out.begin() + header_length_v2);

  Crc16Mcrf4xx crc;
  crc.add(out.subspan(1, header_length_v2 - 1 + length));  // everything after the magic byte
  crc.add(info.crc_extra);
  const std::uint16_t checksum = crc.value();
  out[header_length_v2 + length] = static_cast<std::uint8_t>(checksum & 0xFF);
  out[header_length_v2 + length + 1] = static_cast<std::uint8_t>(checksum >> 8);

  if (signing_) {
    const std::size_t checked = header_length_v2 + length + checksum_length;
    SignatureTrailer trailer;
    trailer.link_id = link_id_;
    trailer.timestamp = std::max(signing_clock_, last_timestamp_ + 1);
    trailer.value = compute_signature(key_, out.first(checked), link_id_, trailer.timestamp);
    write_trailer(trailer, out.subspan(checked).first<signature_length>());
    last_timestamp_ = trailer.timestamp;
  }
  sequence_ = static_cast<std::uint8_t>(sequence_ + 1);
  ++frames_encoded_;
  return total;
}

void Encoder::enable_signing(const SigningKey& key, std::uint8_t link_id, std::uint64_t timestamp) {
  signing_ = true;
  key_ = key;
  link_id_ = link_id;
  signing_clock_ = std::max(signing_clock_, timestamp);
}

}  // namespace driftless::mav

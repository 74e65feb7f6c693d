#pragma once
// MAVLink frame layout constants and the decoded form of one received frame.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "driftless/mavlink/wire.hpp"

namespace driftless::mav {

inline constexpr std::uint8_t magic_v2 = 0xFD;
inline constexpr std::uint8_t magic_v1 = 0xFE;
inline constexpr std::size_t header_length_v2 = 10;  // magic, len, incompat, compat, seq, sysid, compid, msgid[3]
inline constexpr std::size_t header_length_v1 = 6;   // magic, len, seq, sysid, compid, msgid
inline constexpr std::size_t checksum_length = 2;
inline constexpr std::size_t signature_length = 13;  // link id, 48-bit timestamp, 48-bit signature
inline constexpr std::uint8_t incompat_flag_signed = 0x01;
inline constexpr std::uint8_t known_incompat_flags = incompat_flag_signed;
inline constexpr std::size_t max_frame_length_v2 =
    header_length_v2 + max_payload_length + checksum_length + signature_length;

// Bytes on the wire for a v2 frame carrying payload_length payload bytes.
[[nodiscard]] constexpr std::size_t frame_length_v2(std::size_t payload_length, bool is_signed = false) {
  return header_length_v2 + payload_length + checksum_length + (is_signed ? signature_length : 0);
}

struct Frame {
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint32_t message_id = 0;
  std::uint8_t payload_length = 0;  // as received, i.e. after the sender's zero truncation
  PayloadBuffer payload{};          // zero-extended past payload_length
  // Set by a parser that holds a signing key, for a signed frame whose signature it checked.
  bool signature_verified = false;
  std::uint8_t signing_link_id = 0;
  std::uint64_t signing_timestamp = 0;
  std::array<std::uint8_t, 6> signature{};  // the 48-bit signature as received (verified frames)

  [[nodiscard]] bool is_signed() const { return (incompat_flags & incompat_flag_signed) != 0; }
};

// Unpacks a frame into a generated message struct if the ids match.
template <typename Message>
[[nodiscard]] std::optional<Message> decode(const Frame& frame) {
  if (frame.message_id != Message::info.id) return std::nullopt;
  return Message::unpack(frame.payload);
}

}  // namespace driftless::mav

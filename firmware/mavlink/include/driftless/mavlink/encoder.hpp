#pragma once
// Builds MAVLink 2 frames into a caller's buffer. No heap, no exceptions: usable in the firmware
// loop. One Encoder per link, because the sequence number is per link.
#include <cstddef>
#include <cstdint>
#include <span>

#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/message_info.hpp"
#include "driftless/mavlink/wire.hpp"

namespace driftless::mav {

class Encoder {
 public:
  Encoder(std::uint8_t system_id, std::uint8_t component_id) : system_id_(system_id), component_id_(component_id) {}

  // Packs a generated message and frames it. Returns the frame length written to out, or 0 if the
  // frame does not fit out (nothing is written and the sequence number is not used).
  template <typename Message>
  [[nodiscard]] std::size_t encode(const Message& message, std::span<std::uint8_t> out) {
    PayloadBuffer payload{};
    message.pack(payload);
    return encode_payload(Message::info, std::span<const std::uint8_t>(payload).first(Message::info.max_payload_length),
                          out);
  }

  // Frames an already packed payload: trailing zeros are removed (the first byte is always kept)
  // and the CRC is seeded with the message's CRC_EXTRA. Returns 0 if the payload is longer than
  // the message allows or the frame does not fit out.
  [[nodiscard]] std::size_t encode_payload(const MessageInfo& info, std::span<const std::uint8_t> payload,
                                           std::span<std::uint8_t> out);

  [[nodiscard]] std::uint8_t next_sequence() const { return sequence_; }
  [[nodiscard]] std::uint64_t frames_encoded() const { return frames_encoded_; }
  [[nodiscard]] std::uint64_t frames_refused() const { return frames_refused_; }
  [[nodiscard]] std::uint8_t system_id() const { return system_id_; }
  [[nodiscard]] std::uint8_t component_id() const { return component_id_; }

 private:
  std::uint8_t system_id_;
  std::uint8_t component_id_;
  std::uint8_t sequence_ = 0;
  std::uint64_t frames_encoded_ = 0;
  std::uint64_t frames_refused_ = 0;
};

// Length of the payload once trailing zero bytes are removed (never below 1).
[[nodiscard]] std::size_t truncated_length(std::span<const std::uint8_t> payload);

}  // namespace driftless::mav

#pragma once
// Builds MAVLink 2 frames into a caller's buffer. No heap, no exceptions: usable in the firmware
// loop. One Encoder per link, because the sequence number (and the signing timestamp) is per link.
#include <cstddef>
#include <cstdint>
#include <span>

#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/message_info.hpp"
#include "driftless/mavlink/signing.hpp"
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

  // From now on every frame is signed with `key` on `link_id`. Each frame's timestamp is the
  // signing clock (set_signing_time) or, if that has not moved on, one tick after the last frame's,
  // so timestamps rise strictly as the spec requires.
  void enable_signing(const SigningKey& key, std::uint8_t link_id, std::uint64_t timestamp);
  void set_signing_time(std::uint64_t timestamp) {
    if (timestamp > signing_clock_) signing_clock_ = timestamp;
  }
  [[nodiscard]] bool signing() const { return signing_; }
  [[nodiscard]] std::uint64_t last_signing_timestamp() const { return last_timestamp_; }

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
  bool signing_ = false;
  SigningKey key_{};
  std::uint8_t link_id_ = 0;
  std::uint64_t signing_clock_ = 0;
  std::uint64_t last_timestamp_ = 0;
};

// Length of the payload once trailing zero bytes are removed (never below 1).
[[nodiscard]] std::size_t truncated_length(std::span<const std::uint8_t> payload);

}  // namespace driftless::mav

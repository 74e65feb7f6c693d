#pragma once
// Byte-wise MAVLink receiver. No heap, bounded work per byte: usable in the firmware loop.
//
// Accepts MAVLink 2 frames whose message id is in the table and whose length and CRC (seeded with
// the message's CRC_EXTRA) check out; truncated payloads are zero-extended. A frame is delivered
// as soon as its CRC arrives: without a signing key the 13 signature bytes of a signed frame are not
// verified, so they are searched for frames like any other bytes (and not counted as dropped).
// With a key (set_signing_key) a signed frame waits for its signature and is delivered only when
// it matches; one that does not is a false candidate like a bad CRC. Whether unsigned frames are
// welcome, and replay protection, are the receiver's to decide (signing.hpp: judge_signature).
// MAVLink 1 frames are recognised and skipped.
//
// Resynchronisation: the candidate frame is buffered, and when it turns out false (bad CRC, bad
// length, unknown flags) the search restarts at the byte after its start byte, so a clean frame
// that follows garbage or a truncated frame is never lost.
//
// Frames with an unknown message id cannot be CRC-checked. They are counted as unknown when their
// declared length ends at another start byte (or at the end of the stream), which garbage rarely
// does; either way the search also restarts inside them, so nothing real is swallowed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/message_info.hpp"
#include "driftless/mavlink/signing.hpp"

namespace driftless::mav {

struct ParserStats {
  std::uint64_t frames_ok = 0;            // MAVLink 2 frames delivered
  std::uint64_t crc_errors = 0;           // known id, checksum wrong
  std::uint64_t length_errors = 0;        // known id, payload longer than the definition allows, or empty
  std::uint64_t incompatible_frames = 0;  // incompat_flags bits we do not understand (must drop)
  std::uint64_t unknown_messages = 0;     // plausible frames whose message id is not in the table
  std::uint64_t v1_frames = 0;            // MAVLink 1 frames recognised and skipped
  std::uint64_t signed_frames = 0;        // delivered frames that carried a signature
  std::uint64_t signature_errors = 0;     // signed frames, CRC good, whose signature did not match the key
  std::uint64_t bytes_dropped = 0;        // bytes outside delivered, MAVLink 1 or unknown frames
  std::uint64_t sequence_gaps = 0;        // frames missing by the per-source sequence numbers
  std::uint64_t untracked_source_frames = 0;  // frames from sources beyond the tracking table
  std::uint32_t last_unknown_message_id = 0;
  std::uint8_t last_unknown_system_id = 0;
  std::uint8_t last_unknown_component_id = 0;
};

struct SourceSequence {
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint8_t last_sequence = 0;
  std::uint64_t frames = 0;
  std::uint64_t lost = 0;  // frames missing between received ones
};

class Parser {
 public:
  static constexpr std::size_t max_tracked_sources = 16;

  explicit Parser(std::span<const MessageInfo> messages = dialect_messages) : messages_(messages) {}

  // Feeds bytes; on_frame(const Frame&) is called for every frame completed by them.
  template <typename OnFrame>
  void feed(std::span<const std::uint8_t> bytes, OnFrame&& on_frame) {
    for (const std::uint8_t byte : bytes) {
      push_byte(byte);
      while (extract(frame_)) on_frame(std::as_const(frame_));
    }
  }
  template <typename OnFrame>
  void feed(std::uint8_t byte, OnFrame&& on_frame) {
    feed(std::span<const std::uint8_t>(&byte, 1), std::forward<OnFrame>(on_frame));
  }

  // End of stream (end of file, closed port): a frame cut short can no longer complete, so the
  // search restarts after it and any frames behind it are delivered. The parser is then empty.
  template <typename OnFrame>
  void finish(OnFrame&& on_frame) {
    end_of_stream_ = true;
    while (extract(frame_)) on_frame(std::as_const(frame_));
    end_of_stream_ = false;
  }

  // Signed frames are verified with this key from now on.
  void set_signing_key(const SigningKey& key) {
    key_ = key;
    has_key_ = true;
  }

  [[nodiscard]] const ParserStats& stats() const { return stats_; }
  [[nodiscard]] std::span<const SourceSequence> sources() const {
    return std::span<const SourceSequence>(sources_).first(source_count_);
  }
  // Bytes held for a frame not yet complete.
  [[nodiscard]] std::size_t pending_bytes() const { return size_; }

 private:
  void push_byte(std::uint8_t byte);
  bool extract(Frame& out);
  void drop_front(std::size_t count);
  void reject_candidate(std::uint64_t& error_counter);
  void consume_front(std::size_t count);
  void track_sequence(const Frame& frame);

  std::span<const MessageInfo> messages_;
  // One maximum-size frame plus the byte after it (the boundary check of unknown frames).
  std::array<std::uint8_t, max_frame_length_v2 + 1> buffer_{};
  std::size_t size_ = 0;
  std::size_t unverified_bytes_ = 0;  // bytes of a reported unknown frame or a signature still to be rescanned
  bool end_of_stream_ = false;
  bool has_key_ = false;
  SigningKey key_{};
  Frame frame_{};
  ParserStats stats_{};
  std::array<SourceSequence, max_tracked_sources> sources_{};
  std::size_t source_count_ = 0;
};

}  // namespace driftless::mav

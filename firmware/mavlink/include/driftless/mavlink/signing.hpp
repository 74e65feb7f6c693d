#pragma once
// MAVLink 2 message signing (mavlink.io/en/guide/message_signing.html): a 13-byte trailer of link
// id, 48-bit timestamp (10 µs since 2015-01-01 GMT) and the first 48 bits of
// SHA-256(secret key + frame up to its CRC + link id + timestamp). It proves who sent a frame and
// that it arrived as sent: a frame the CRC-16 passes by chance (about 1 in 65 536 damaged frames)
// still needs the 48-bit signature to match.
//
// Heap-free and free of I/O (sha256.hpp keeps its state in the caller's object), so the unit, on
// a Linux board or a microcontroller, signs and checks in its loop with the code the laptop tools use.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "driftless/mavlink/frame.hpp"

namespace driftless::mav {

inline constexpr std::size_t signing_key_length = 32;
inline constexpr std::size_t signature_value_length = 6;
// 2015-01-01 00:00:00 UTC in Unix seconds: the signing timestamp's epoch.
inline constexpr std::uint64_t signing_epoch_unix_s = 1'420'070'400;
inline constexpr std::uint64_t signing_ticks_per_second = 100'000;  // 10 µs units
inline constexpr std::uint64_t max_signing_timestamp = (std::uint64_t{1} << 48) - 1;
// A stream not seen before is accepted only if its timestamp is at most this far behind the
// receiver's own (the spec's one minute): an old recording replayed on a new link id is refused.
inline constexpr std::uint64_t new_stream_tolerance_ticks = 60 * signing_ticks_per_second;

using SigningKey = std::array<std::uint8_t, signing_key_length>;
using SignatureValue = std::array<std::uint8_t, signature_value_length>;

// The key as 64 hexadecimal digits (either case, surrounding white space ignored); nullopt for
// anything else. An all-zero key is refused too: it is what an unset key looks like.
[[nodiscard]] std::optional<SigningKey> parse_signing_key_hex(std::string_view text);

// Signing timestamp for a Unix time in microseconds (0 before the epoch, clamped to 48 bits).
[[nodiscard]] std::uint64_t signing_timestamp_from_unix_usec(std::uint64_t unix_usec);

// The 48-bit signature of `frame_to_crc` (magic byte through CRC, the signed flag already set).
[[nodiscard]] SignatureValue compute_signature(const SigningKey& key, std::span<const std::uint8_t> frame_to_crc,
                                               std::uint8_t link_id, std::uint64_t timestamp);

// Fields of a received trailer.
struct SignatureTrailer {
  std::uint8_t link_id = 0;
  std::uint64_t timestamp = 0;
  SignatureValue value{};
};
[[nodiscard]] SignatureTrailer read_trailer(std::span<const std::uint8_t, signature_length> trailer);
void write_trailer(const SignatureTrailer& trailer, std::span<std::uint8_t, signature_length> out);

// What a receiver decides about one frame's signature, given the frames it accepted before.
enum class SignatureVerdict : std::uint8_t {
  accepted,   // signed with our key, newer than anything from its stream
  unsigned_frame,
  bad_signature,
  replayed,   // a stream's timestamp not newer than its last accepted one
  too_old,    // a new stream more than a minute behind the receiver's timestamp
};
[[nodiscard]] std::string_view verdict_name(SignatureVerdict verdict);

// The spec's replay protection: one last timestamp per (system, component, link) stream and the
// receiver's own timestamp, which follows the newest accepted frame. Bounded table: when it is
// full the stream least recently heard from gives way.
class ReplayGuard {
 public:
  static constexpr std::size_t max_streams = 16;

  // `local_timestamp`: the receiver's own signing time (its clock, or 0 when it has none: then
  // every new stream is accepted and only streams seen before are protected).
  explicit ReplayGuard(std::uint64_t local_timestamp = 0) : local_timestamp_(local_timestamp) {}

  // Only frames whose signature checked out come here; accepted ones update the stream.
  [[nodiscard]] SignatureVerdict admit(std::uint8_t system_id, std::uint8_t component_id, std::uint8_t link_id,
                                       std::uint64_t timestamp);
  void advance_local_timestamp(std::uint64_t timestamp);
  [[nodiscard]] std::uint64_t local_timestamp() const { return local_timestamp_; }

 private:
  struct StreamState {
    std::uint8_t system_id = 0;
    std::uint8_t component_id = 0;
    std::uint8_t link_id = 0;
    std::uint64_t last_timestamp = 0;
    std::uint64_t last_used = 0;
  };
  std::array<StreamState, max_streams> streams_{};
  std::size_t stream_count_ = 0;
  std::uint64_t admissions_ = 0;
  // The newest timestamp of a stream that gave way: a stream not in the table must be newer, so
  // that evicting a stream does not let its old frames in again.
  std::uint64_t evicted_floor_ = 0;
  std::uint64_t local_timestamp_;
};

// The verdict on a frame delivered by a parser holding the key (parsers without one never verify,
// so their signed frames come out as bad signatures).
[[nodiscard]] SignatureVerdict judge_signature(const Frame& frame, ReplayGuard& guard);

// Counts per verdict, as a receiver reports them.
struct SignatureCounts {
  std::uint64_t accepted = 0;
  std::uint64_t unsigned_frames = 0;
  std::uint64_t bad_signatures = 0;
  std::uint64_t replayed = 0;
  std::uint64_t too_old = 0;
  void count(SignatureVerdict verdict);
  [[nodiscard]] std::uint64_t refused() const { return unsigned_frames + bad_signatures + replayed + too_old; }
};

}  // namespace driftless::mav

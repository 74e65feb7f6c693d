#include "driftless/mavlink/signing.hpp"

#include <algorithm>

#include "driftless/mavlink/sha256.hpp"

namespace driftless::mav {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::optional<SigningKey> parse_signing_key_hex(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  if (text.size() != 2 * signing_key_length) return std::nullopt;
  SigningKey key{};
  for (std::size_t i = 0; i < signing_key_length; ++i) {
    const int high = hex_digit(text[2 * i]);
    const int low = hex_digit(text[2 * i + 1]);
    if (high < 0 || low < 0) return std::nullopt;
    key[i] = static_cast<std::uint8_t>(high * 16 + low);
  }
  if (std::all_of(key.begin(), key.end(), [](std::uint8_t b) { return b == 0; })) return std::nullopt;
  return key;
}

std::uint64_t signing_timestamp_from_unix_usec(std::uint64_t unix_usec) {
  constexpr std::uint64_t epoch_usec = signing_epoch_unix_s * 1'000'000;
  if (unix_usec <= epoch_usec) return 0;
  return std::min((unix_usec - epoch_usec) / 10, max_signing_timestamp);
}

SignatureValue compute_signature(const SigningKey& key, std::span<const std::uint8_t> frame_to_crc,
                                 std::uint8_t link_id, std::uint64_t timestamp) {
  std::array<std::uint8_t, 7> link_and_time{};
  link_and_time[0] = link_id;
  for (std::size_t i = 0; i < 6; ++i) link_and_time[1 + i] = static_cast<std::uint8_t>(timestamp >> (8 * i));
  Sha256 sha;
  sha.update(key);
  sha.update(frame_to_crc);
  sha.update(link_and_time);
  const Sha256::Digest digest = sha.finish();
  SignatureValue value{};
  std::copy_n(digest.begin(), value.size(), value.begin());  // the first 48 bits
  return value;
}

SignatureTrailer read_trailer(std::span<const std::uint8_t, signature_length> trailer) {
  SignatureTrailer t;
  t.link_id = trailer[0];
  for (std::size_t i = 0; i < 6; ++i) t.timestamp |= std::uint64_t{trailer[1 + i]} << (8 * i);
  std::copy_n(trailer.begin() + 7, signature_value_length, t.value.begin());
  return t;
}

void write_trailer(const SignatureTrailer& trailer, std::span<std::uint8_t, signature_length> out) {
  out[0] = trailer.link_id;
  for (std::size_t i = 0; i < 6; ++i) out[1 + i] = static_cast<std::uint8_t>(trailer.timestamp >> (8 * i));
  std::copy(trailer.value.begin(), trailer.value.end(), out.begin() + 7);
}

std::string_view verdict_name(SignatureVerdict verdict) {
  switch (verdict) {
    case SignatureVerdict::accepted: return "accepted";
    case SignatureVerdict::unsigned_frame: return "unsigned";
    case SignatureVerdict::bad_signature: return "bad signature";
    case SignatureVerdict::replayed: return "replayed";
    case SignatureVerdict::too_old: return "too old";
  }
  return "?";
}

SignatureVerdict ReplayGuard::admit(std::uint8_t system_id, std::uint8_t component_id, std::uint8_t link_id,
                                    std::uint64_t timestamp) {
  ++admissions_;
  StreamState* stream = nullptr;
  for (std::size_t i = 0; i < stream_count_; ++i) {
    StreamState& s = streams_[i];
    if (s.system_id == system_id && s.component_id == component_id && s.link_id == link_id) stream = &s;
  }
  if (stream != nullptr) {
    if (timestamp <= stream->last_timestamp) return SignatureVerdict::replayed;
  } else {
    if (timestamp + new_stream_tolerance_ticks < local_timestamp_) return SignatureVerdict::too_old;
    if (timestamp <= evicted_floor_) return SignatureVerdict::replayed;
    if (stream_count_ < streams_.size()) {
      stream = &streams_[stream_count_++];
    } else {
      stream = &*std::min_element(streams_.begin(), streams_.end(),
                                  [](const StreamState& a, const StreamState& b) { return a.last_used < b.last_used; });
      evicted_floor_ = std::max(evicted_floor_, stream->last_timestamp);
    }
    *stream = StreamState{system_id, component_id, link_id, 0, 0};
  }
  stream->last_timestamp = timestamp;
  stream->last_used = admissions_;
  advance_local_timestamp(timestamp);
  return SignatureVerdict::accepted;
}

void ReplayGuard::advance_local_timestamp(std::uint64_t timestamp) { local_timestamp_ = std::max(local_timestamp_, timestamp); }

SignatureVerdict judge_signature(const Frame& frame, ReplayGuard& guard) {
  if (!frame.is_signed()) return SignatureVerdict::unsigned_frame;
  if (!frame.signature_verified) return SignatureVerdict::bad_signature;
  return guard.admit(frame.system_id, frame.component_id, frame.signing_link_id, frame.signing_timestamp);
}

void SignatureCounts::count(SignatureVerdict verdict) {
  switch (verdict) {
    case SignatureVerdict::accepted: ++accepted; break;
    case SignatureVerdict::unsigned_frame: ++unsigned_frames; break;
    case SignatureVerdict::bad_signature: ++bad_signatures; break;
    case SignatureVerdict::replayed: ++replayed; break;
    case SignatureVerdict::too_old: ++too_old; break;
  }
}

}  // namespace driftless::mav

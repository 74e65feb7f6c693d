// The MAVLink v2 parser and its resync on arbitrary bytes, followed by one clean frame from the
// project's encoder. Checked for every delivered frame: it is a message of the dialect within its
// length limits, zero-extended, and its re-serialised bytes (header as received, CRC recomputed)
// stand in the stream in delivery order, complete by the byte whose arrival delivered it — so no
// frame is ever reported whose CRC does not verify, and none waits for bytes its CRC does not
// cover. The clean frame must come out unless a delivered frame (or a MAVLink 1 frame whose CRC
// verifies) really overlaps it; feeding byte by byte and all at once must agree on frames and
// counters. A parser holding a signing key, on the same bytes and a
// clean signed frame after them, delivers no signed frame whose signature does not verify, and
// its byte-wise and whole-buffer feeding agree too. Every STATUSTEXT delivered goes through the
// receiver's chunk reassembly.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/mavlink/signing.hpp"
#include "driftless/mavlink/status_text.hpp"
#include "fuzz_check.hpp"

namespace {

using namespace driftless::mav;

struct Delivered {
  Frame frame;
  std::size_t end = 0;      // bytes fed when it was delivered
  bool at_finish = false;   // delivered by finish(), behind a frame the end of stream cut off
};

std::vector<std::uint8_t> serialised(const Frame& frame, const MessageInfo& info) {
  std::vector<std::uint8_t> out(frame_length_v2(frame.payload_length));
  out[0] = magic_v2;
  out[1] = frame.payload_length;
  out[2] = frame.incompat_flags;
  out[3] = frame.compat_flags;
  out[4] = frame.sequence;
  out[5] = frame.system_id;
  out[6] = frame.component_id;
  out[7] = static_cast<std::uint8_t>(frame.message_id & 0xFF);
  out[8] = static_cast<std::uint8_t>((frame.message_id >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((frame.message_id >> 16) & 0xFF);
  std::copy_n(frame.payload.begin(), frame.payload_length, out.begin() + header_length_v2);
  Crc16Mcrf4xx crc;
  crc.add(std::span<const std::uint8_t>(out).subspan(1, header_length_v2 - 1 + frame.payload_length));
  crc.add(info.crc_extra);
  out[header_length_v2 + frame.payload_length] = static_cast<std::uint8_t>(crc.value() & 0xFF);
  out[header_length_v2 + frame.payload_length + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
  return out;
}

// A MAVLink 1 frame of the dialect whose CRC verifies, starting at `at`: the parser takes it as a
// frame (counted, not delivered), so it may cover the clean frame as a delivered one may.
bool verified_v1_frame_at(std::span<const std::uint8_t> stream, std::size_t at, std::size_t& end) {
  if (at + header_length_v1 > stream.size() || stream[at] != magic_v1) return false;
  const MessageInfo* info = find_message(dialect_messages, stream[at + 5]);
  const std::size_t payload_length = stream[at + 1];
  if (info == nullptr || payload_length > info->max_payload_length) return false;
  const std::size_t crc_offset = at + header_length_v1 + payload_length;
  if (crc_offset + checksum_length > stream.size()) return false;
  Crc16Mcrf4xx crc;
  crc.add(stream.subspan(at + 1, crc_offset - at - 1));
  crc.add(info->crc_extra);
  if (crc.value() != static_cast<std::uint16_t>(stream[crc_offset] | (stream[crc_offset + 1] << 8))) return false;
  end = crc_offset + checksum_length;
  return true;
}

bool same_frame(const Frame& a, const Frame& b) {
  return a.incompat_flags == b.incompat_flags && a.compat_flags == b.compat_flags && a.sequence == b.sequence &&
         a.system_id == b.system_id && a.component_id == b.component_id && a.message_id == b.message_id &&
         a.payload_length == b.payload_length && a.payload == b.payload;
}

bool same_stats(const ParserStats& a, const ParserStats& b) {
  return a.frames_ok == b.frames_ok && a.crc_errors == b.crc_errors && a.length_errors == b.length_errors &&
         a.incompatible_frames == b.incompatible_frames && a.unknown_messages == b.unknown_messages &&
         a.v1_frames == b.v1_frames && a.signed_frames == b.signed_frames && a.bytes_dropped == b.bytes_dropped &&
         a.sequence_gaps == b.sequence_gaps && a.untracked_source_frames == b.untracked_source_frames;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> stream(data, data + size);
  const std::size_t clean_at = stream.size();
  Encoder encoder(42, 17);
  msg::Heartbeat heartbeat{};
  heartbeat.custom_mode = 0x01020304;
  heartbeat.type = 18;
  heartbeat.mavlink_version = 3;
  std::vector<std::uint8_t> clean(max_frame_length_v2);
  clean.resize(encoder.encode(heartbeat, clean));
  stream.insert(stream.end(), clean.begin(), clean.end());

  Parser byte_wise;
  std::vector<Delivered> delivered;
  std::size_t fed = 0;
  for (const std::uint8_t byte : stream) {
    ++fed;
    byte_wise.feed(byte, [&](const Frame& f) { delivered.push_back({f, fed, false}); });
  }
  byte_wise.finish([&](const Frame& f) { delivered.push_back({f, fed, true}); });
  FUZZ_CHECK(byte_wise.stats().frames_ok == delivered.size(), "frames_ok counts the frames delivered");
  FUZZ_CHECK(byte_wise.pending_bytes() == 0, "finish() leaves the parser empty");

  // Each frame is placed at the first place after the previous one where its bytes stand, ending
  // no later than the byte whose arrival delivered it (later is fine: a frame behind a false
  // candidate that was still waiting for bytes comes out once that candidate is refused).
  bool clean_delivered = false;
  std::vector<std::pair<std::size_t, std::size_t>> spans;  // [begin, end) of the delivered frames
  std::size_t placed_up_to = 0;
  for (const Delivered& d : delivered) {
    const MessageInfo* info = find_message(dialect_messages, d.frame.message_id);
    FUZZ_CHECK(info != nullptr, "only messages of the dialect are delivered");
    FUZZ_CHECK(d.frame.payload_length >= 1 && d.frame.payload_length <= info->max_payload_length,
               "payload length within the definition");
    FUZZ_CHECK(std::all_of(d.frame.payload.begin() + d.frame.payload_length, d.frame.payload.end(),
                           [](std::uint8_t b) { return b == 0; }),
               "payload zero-extended past its length");
    FUZZ_CHECK((d.frame.incompat_flags & ~known_incompat_flags) == 0, "no unknown incompat flag is delivered");
    const std::vector<std::uint8_t> bytes = serialised(d.frame, *info);
    const auto fed_then = std::span<const std::uint8_t>(stream).first(d.end);
    const auto found = std::search(fed_then.begin() + static_cast<std::ptrdiff_t>(placed_up_to), fed_then.end(),
                                   bytes.begin(), bytes.end());
    FUZZ_CHECK(found != fed_then.end(),
               "a delivered frame is bytes that arrived, in order, CRC included and nothing after the CRC needed");
    const auto begin = static_cast<std::size_t>(found - fed_then.begin());
    spans.emplace_back(begin, begin + bytes.size());
    placed_up_to = begin + bytes.size();
    if (begin == clean_at && bytes == clean) clean_delivered = true;
  }
  if (!clean_delivered) {
    bool overlapped = std::any_of(spans.begin(), spans.end(), [&](const auto& span) {
      return span.first < clean_at + clean.size() && span.second > clean_at;
    });
    // A MAVLink 1 frame whose CRC happens to verify over noise and the clean frame's first bytes
    // is a frame to the parser (found by this harness after 934 461 runs: a 1-in-65 536 match).
    for (std::size_t at = 0; !overlapped && at < clean_at && byte_wise.stats().v1_frames > 0; ++at) {
      std::size_t end = 0;
      overlapped = verified_v1_frame_at(stream, at, end) && end > clean_at;
    }
    FUZZ_CHECK(overlapped, "resync never loses a clean frame that no delivered frame overlaps");
  }

  Parser whole;
  std::vector<Frame> frames;
  whole.feed(std::span<const std::uint8_t>(stream), [&](const Frame& f) { frames.push_back(f); });
  whole.finish([&](const Frame& f) { frames.push_back(f); });
  FUZZ_CHECK(frames.size() == delivered.size(), "byte-wise and whole-buffer feeding deliver the same frames");
  for (std::size_t i = 0; i < frames.size(); ++i)
    FUZZ_CHECK(same_frame(frames[i], delivered[i].frame), "byte-wise and whole-buffer frames agree");
  FUZZ_CHECK(same_stats(whole.stats(), byte_wise.stats()), "byte-wise and whole-buffer counters agree");

  // Whatever STATUSTEXT chunks arrive, in whatever order, the receiver's reassembly stays within
  // its buffer and a single-frame text is whole.
  StatusTextAssembler texts;
  std::size_t texts_delivered = 0;
  const auto check_text = [&](const StatusText& t) {
    ++texts_delivered;
    FUZZ_CHECK(t.text.size() <= kStatusTextMaxChunks * kStatusTextChunkLength, "a reassembled text fits its buffer");
  };
  for (const Frame& f : frames) {
    const auto m = decode<msg::Statustext>(f);
    if (!m) continue;
    const std::size_t before = texts_delivered;
    texts.add(*m, check_text);
    if (m->id == 0) FUZZ_CHECK(texts_delivered > before, "a single-frame text is delivered at once");
  }
  texts.finish(check_text);

  SigningKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(0xA5 ^ (7 * i));
  Encoder signer(42, 18);
  signer.enable_signing(key, 3, 123456789);
  std::vector<std::uint8_t> signed_clean(max_frame_length_v2);
  signed_clean.resize(signer.encode(heartbeat, signed_clean));
  stream.insert(stream.end(), signed_clean.begin(), signed_clean.end());
  std::vector<Frame> keyed_whole;
  std::vector<Frame> keyed_bytes;
  Parser keyed;
  keyed.set_signing_key(key);
  keyed.feed(std::span<const std::uint8_t>(stream), [&](const Frame& f) { keyed_whole.push_back(f); });
  keyed.finish([&](const Frame& f) { keyed_whole.push_back(f); });
  Parser keyed_byte_wise;
  keyed_byte_wise.set_signing_key(key);
  for (const std::uint8_t byte : stream) keyed_byte_wise.feed(byte, [&](const Frame& f) { keyed_bytes.push_back(f); });
  keyed_byte_wise.finish([&](const Frame& f) { keyed_bytes.push_back(f); });
  FUZZ_CHECK(keyed_whole.size() == keyed_bytes.size(), "keyed: byte-wise and whole-buffer feeding deliver the same frames");
  for (std::size_t i = 0; i < keyed_whole.size(); ++i) {
    const Frame& f = keyed_whole[i];
    FUZZ_CHECK(i >= keyed_bytes.size() || same_frame(f, keyed_bytes[i]), "keyed: byte-wise and whole-buffer frames agree");
    if (!f.is_signed()) continue;
    FUZZ_CHECK(f.signature_verified, "a keyed parser delivers no signed frame it did not verify");
    const std::vector<std::uint8_t> bytes = serialised(f, *find_message(dialect_messages, f.message_id));
    FUZZ_CHECK(compute_signature(key, bytes, f.signing_link_id, f.signing_timestamp) == f.signature,
               "a delivered signature matches the frame and the key");
  }
  FUZZ_CHECK(keyed.pending_bytes() == 0, "keyed: finish() leaves the parser empty");
  return 0;
}

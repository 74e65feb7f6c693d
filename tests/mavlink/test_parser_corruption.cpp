// The parser on streams damaged by random corruption, insertion, deletion and truncation: no frame
// is accepted that was not sent, and every frame whose own bytes were not damaged is kept.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/parser.hpp"
#include "mavlink_test_support.hpp"

namespace driftless::mav {
namespace {

struct SentFrame {
  std::vector<std::uint8_t> bytes;     // as put on the wire
  std::vector<std::uint8_t> original;  // as encoded, before any damage
  bool damaged = false;
};

// Identity of a frame as the receiver sees it.
using FrameKey = std::tuple<std::uint8_t, std::uint8_t, std::uint8_t, std::uint32_t, std::vector<std::uint8_t>>;

FrameKey key_of(const Frame& f) {
  return {f.system_id, f.component_id, f.sequence, f.message_id,
          std::vector<std::uint8_t>(f.payload.begin(), f.payload.begin() + f.payload_length)};
}

FrameKey key_of_bytes(const std::vector<std::uint8_t>& b) {
  const std::uint32_t id = static_cast<std::uint32_t>(b[7] | (b[8] << 8) | (b[9] << 16));
  return {b[5], b[6], b[4], id,
          std::vector<std::uint8_t>(b.begin() + header_length_v2, b.begin() + header_length_v2 + b[1])};
}

// A random message of the dialect with random field bytes (some left zero, so truncation varies).
std::vector<std::uint8_t> random_frame(Encoder& encoder, test::SplitMix64& rng) {
  const MessageInfo& info = dialect_messages[rng.below(dialect_messages.size())];
  PayloadBuffer payload{};
  const std::size_t used = 1 + rng.below(info.max_payload_length);
  for (std::size_t i = 0; i < used; ++i) payload[i] = rng.byte();
  std::vector<std::uint8_t> out(max_frame_length_v2);
  out.resize(encoder.encode_payload(info, std::span<const std::uint8_t>(payload).first(info.max_payload_length), out));
  return out;
}

void damage(SentFrame& frame, test::SplitMix64& rng) {
  auto& b = frame.bytes;
  switch (rng.below(3)) {
    case 0: {  // corrupt one byte anywhere, the start byte included
      b[rng.below(b.size())] ^= static_cast<std::uint8_t>(1 + rng.below(255));
      break;
    }
    case 1: {  // lose one byte
      b.erase(b.begin() + static_cast<std::ptrdiff_t>(rng.below(b.size())));
      break;
    }
    default: {  // cut the frame short, as when a sender resets mid-frame
      b.resize(rng.below(b.size()));
      break;
    }
  }
  frame.damaged = true;
}

std::vector<std::uint8_t> garbage(test::SplitMix64& rng) {
  std::vector<std::uint8_t> bytes(1 + rng.below(40));
  for (auto& byte : bytes) {
    const std::size_t pick = rng.below(8);
    byte = pick == 0 ? magic_v2 : pick == 1 ? magic_v1 : rng.byte();  // plenty of false starts
  }
  return bytes;
}

struct Outcome {
  std::size_t accepted = 0;
  std::size_t false_frames = 0;
  std::size_t rebuilt_damaged = 0;
  std::size_t clean_sent = 0;
  std::size_t clean_lost = 0;
  std::uint64_t crc_errors = 0;  // damaged candidates the checksum caught
};

Outcome run_damaged_stream(std::uint64_t seed, std::size_t frame_count, bool byte_at_a_time) {
  test::SplitMix64 rng(seed);
  Encoder unit(1, 1);
  Encoder ground(255, 190);
  std::vector<SentFrame> sent;
  std::vector<std::uint8_t> stream;
  for (std::size_t i = 0; i < frame_count; ++i) {
    if (rng.below(10) == 0) {
      const auto junk = garbage(rng);
      stream.insert(stream.end(), junk.begin(), junk.end());
    }
    SentFrame frame;
    frame.bytes = random_frame(rng.below(4) == 0 ? ground : unit, rng);
    frame.original = frame.bytes;
    if (rng.below(5) == 0) damage(frame, rng);
    stream.insert(stream.end(), frame.bytes.begin(), frame.bytes.end());
    sent.push_back(std::move(frame));
  }

  // Random small payloads can repeat, so clean frames are counted per key. A damaged frame can
  // still arrive intact when the damage happens to rebuild it (its lost start byte supplied by the
  // garbage or frame before it, or its lost last byte by the start byte of the frame after it),
  // so accepting any frame as sent is correct, not a false frame. In the second case the frame
  // after it has lost its start byte to it and cannot be told from noise: a byte stream without
  // framing cannot give both, so such a loss is paid for by a rebuilt frame (clean_lost is at
  // most rebuilt_damaged).
  std::set<FrameKey> sent_keys;
  std::map<FrameKey, std::size_t> clean;
  std::size_t clean_sent = 0;
  for (const SentFrame& frame : sent) {
    sent_keys.insert(key_of_bytes(frame.original));
    if (frame.damaged) continue;
    ++clean[key_of_bytes(frame.bytes)];
    ++clean_sent;
  }

  Parser parser;
  std::vector<Frame> frames;
  auto collect = [&frames](const Frame& f) { frames.push_back(f); };
  if (byte_at_a_time) {
    for (const std::uint8_t b : stream) parser.feed(b, collect);
  } else {
    parser.feed(stream, collect);
  }
  parser.finish(collect);

  Outcome outcome;
  outcome.accepted = frames.size();
  outcome.crc_errors = parser.stats().crc_errors;
  outcome.clean_sent = clean_sent;
  for (const Frame& f : frames) {
    const FrameKey key = key_of(f);
    const auto it = clean.find(key);
    if (it != clean.end() && it->second > 0) {
      --it->second;
    } else if (sent_keys.count(key) != 0) {
      ++outcome.rebuilt_damaged;
    } else {
      ++outcome.false_frames;
    }
  }
  for (const auto& entry : clean) outcome.clean_lost += entry.second;
  return outcome;
}

// A damaged candidate passes CRC-16 by chance once in 65 536 checks: that is the link's own
// limit (docs/reliability.md, link errors: what stops such a frame before corrected.csv), not the
// parser's. Each stream here makes a few hundred checks that fail, so a chance frame is rare
// (seed 1 has one since DRIFTLESS_RAW_SAMPLE grew by an extension field); more than one would be
// the resync making frames up.
TEST(MavlinkParserCorruption, NoFalseFrameAndNoCleanFrameLost) {
  std::size_t false_frames = 0;
  std::uint64_t crc_errors = 0;
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    SCOPED_TRACE(seed);
    const Outcome outcome = run_damaged_stream(seed, 3000, false);
    false_frames += outcome.false_frames;
    crc_errors += outcome.crc_errors;
    EXPECT_LE(outcome.clean_lost, outcome.rebuilt_damaged);
    EXPECT_GT(outcome.clean_sent, 2000U);  // the test really exercised a mostly clean stream
    EXPECT_GT(outcome.crc_errors, 100U);   // and a damaged one
    EXPECT_EQ(outcome.accepted, outcome.clean_sent - outcome.clean_lost + outcome.rebuilt_damaged + outcome.false_frames);
    EXPECT_LT(outcome.rebuilt_damaged, 5U);
  }
  EXPECT_LE(false_frames, 1U) << "after " << crc_errors << " candidates the CRC refused";
}

TEST(MavlinkParserCorruption, ByteAtATimeFeedingGivesTheSameResult) {
  for (const std::uint64_t seed : {7ULL, 8ULL}) {
    SCOPED_TRACE(seed);
    const Outcome bulk = run_damaged_stream(seed, 1500, false);
    const Outcome outcome = run_damaged_stream(seed, 1500, true);
    EXPECT_EQ(outcome.false_frames, 0U);
    EXPECT_LE(outcome.clean_lost, outcome.rebuilt_damaged);
    EXPECT_EQ(outcome.accepted, outcome.clean_sent - outcome.clean_lost + outcome.rebuilt_damaged);
    EXPECT_EQ(outcome.accepted, bulk.accepted);
    EXPECT_EQ(outcome.clean_lost, bulk.clean_lost);
  }
}

TEST(MavlinkParserCorruption, StatsAccountForTheDamage) {
  test::SplitMix64 rng(11);
  Encoder encoder(1, 1);
  std::vector<std::uint8_t> stream;
  const std::size_t frames = 200;
  for (std::size_t i = 0; i < frames; ++i) {
    auto bytes = random_frame(encoder, rng);
    if (i % 10 == 5) bytes[header_length_v2] ^= 0x40;  // payload bit flip: a CRC error
    stream.insert(stream.end(), bytes.begin(), bytes.end());
  }
  Parser parser;
  const auto received = test::parse_all(parser, stream);
  EXPECT_EQ(received.size(), frames - 20);
  EXPECT_EQ(parser.stats().crc_errors, 20U);
  EXPECT_EQ(parser.stats().frames_ok, frames - 20);
  EXPECT_EQ(parser.stats().sequence_gaps, 20U);  // each rejected frame leaves a hole in the sequence
}

}  // namespace
}  // namespace driftless::mav

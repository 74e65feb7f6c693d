// Parser behaviour on flags, unknown ids, signatures, bad lengths and sequence numbers.
#include <gtest/gtest.h>

#include <vector>

#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/parser.hpp"
#include "mavlink_test_support.hpp"

namespace driftless::mav {
namespace {

void append(std::vector<std::uint8_t>& stream, const std::vector<std::uint8_t>& bytes) {
  stream.insert(stream.end(), bytes.begin(), bytes.end());
}

// Rewrites the CRC of a v2 frame whose header was edited (the CRC covers the header).
void reseal(std::vector<std::uint8_t>& frame, std::uint8_t crc_extra) {
  const std::size_t crc_offset = header_length_v2 + frame[1];
  Crc16Mcrf4xx crc;
  crc.add(std::span<const std::uint8_t>(frame).subspan(1, crc_offset - 1));
  crc.add(crc_extra);
  frame[crc_offset] = static_cast<std::uint8_t>(crc.value() & 0xFF);
  frame[crc_offset + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
}

TEST(MavlinkParser, SignedFrameIsDeliveredAndItsSignatureSkipped) {
  Encoder encoder(3, 4);
  auto signed_frame = test::encode_frame(encoder, test::distinct_nonzero_message<msg::DriftlessBias>());
  signed_frame[2] = incompat_flag_signed;
  reseal(signed_frame, msg::DriftlessBias::info.crc_extra);
  for (std::uint8_t i = 0; i < signature_length; ++i) signed_frame.push_back(i == 0 ? 0xFD : 0xAA);
  std::vector<std::uint8_t> stream = signed_frame;
  append(stream, test::encode_frame(encoder, msg::Heartbeat{}));

  Parser parser;
  const auto frames = test::parse_all(parser, stream);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_TRUE(frames[0].is_signed());
  EXPECT_TRUE(*decode<msg::DriftlessBias>(frames[0]) == test::distinct_nonzero_message<msg::DriftlessBias>());
  EXPECT_EQ(frames[1].message_id, msg::Heartbeat::info.id);
  EXPECT_EQ(parser.stats().signed_frames, 1U);
  EXPECT_EQ(parser.stats().bytes_dropped, 0U);
}

TEST(MavlinkParser, UnknownIncompatFlagDropsTheFrame) {
  Encoder encoder(1, 1);
  auto frame = test::encode_frame(encoder, msg::Heartbeat{});
  frame[2] = 0x02;
  reseal(frame, msg::Heartbeat::info.crc_extra);
  Parser parser;
  EXPECT_TRUE(test::parse_all(parser, frame).empty());
  EXPECT_EQ(parser.stats().incompatible_frames, 1U);
}

TEST(MavlinkParser, UnknownMessageIdIsCountedAndReported) {
  constexpr MessageInfo foreign{999'999, "FOREIGN", 7, 4, 4};
  Encoder other_dialect(9, 8);
  std::vector<std::uint8_t> stream(max_frame_length_v2);
  const std::array<std::uint8_t, 4> payload{1, 2, 3, 4};
  stream.resize(other_dialect.encode_payload(foreign, payload, stream));
  Encoder ours(1, 1);
  append(stream, test::encode_frame(ours, msg::Heartbeat{}));

  Parser parser;
  const auto frames = test::parse_all(parser, stream);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].message_id, 0U);
  EXPECT_EQ(parser.stats().unknown_messages, 1U);
  EXPECT_EQ(parser.stats().last_unknown_message_id, 999'999U);
  EXPECT_EQ(parser.stats().last_unknown_system_id, 9);
  EXPECT_EQ(parser.stats().last_unknown_component_id, 8);
  EXPECT_EQ(parser.stats().bytes_dropped, 0U);
}

TEST(MavlinkParser, OverlongPayloadForAKnownIdIsALengthError) {
  Encoder encoder(1, 1);
  std::vector<std::uint8_t> stream = {magic_v2, 20, 0, 0, 0, 1, 1, 0, 0, 0};  // HEARTBEAT claiming 20 bytes
  append(stream, test::encode_frame(encoder, msg::Heartbeat{}));
  Parser parser;
  const auto frames = test::parse_all(parser, stream);
  EXPECT_EQ(frames.size(), 1U);
  EXPECT_EQ(parser.stats().length_errors, 1U);
  EXPECT_EQ(parser.stats().bytes_dropped, 10U);
}

TEST(MavlinkParser, FrameBehindATruncatedFrameSurvivesTheEndOfStream) {
  Encoder encoder(1, 1);
  auto cut = test::encode_frame(encoder, test::distinct_nonzero_message<msg::DriftlessRawSample>());
  cut.resize(40);  // its declared 90 bytes reach past the end of the stream
  std::vector<std::uint8_t> stream = cut;
  const auto heartbeat = test::encode_frame(encoder, msg::Heartbeat{});
  append(stream, heartbeat);

  Parser parser;
  std::vector<Frame> frames;
  parser.feed(stream, [&frames](const Frame& f) { frames.push_back(f); });
  EXPECT_TRUE(frames.empty());  // still waiting for the truncated frame's remaining bytes
  EXPECT_EQ(parser.pending_bytes(), stream.size());
  parser.finish([&frames](const Frame& f) { frames.push_back(f); });
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].message_id, 0U);
  EXPECT_EQ(parser.stats().bytes_dropped, 40U);
  EXPECT_EQ(parser.pending_bytes(), 0U);
}

TEST(MavlinkParser, SequenceGapsAreCountedPerSource) {
  Encoder unit(1, 1);
  Encoder ground(255, 190);
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 10; ++i) {
    const auto frame = test::encode_frame(unit, msg::Heartbeat{});
    if (i != 3 && i != 4 && i != 8) append(stream, frame);  // three frames lost on the link
    append(stream, test::encode_frame(ground, msg::Heartbeat{}));
  }
  Parser parser;
  EXPECT_EQ(test::parse_all(parser, stream).size(), 17U);
  EXPECT_EQ(parser.stats().sequence_gaps, 3U);
  ASSERT_EQ(parser.sources().size(), 2U);
  EXPECT_EQ(parser.sources()[0].system_id, 1);
  EXPECT_EQ(parser.sources()[0].lost, 3U);
  EXPECT_EQ(parser.sources()[0].frames, 7U);
  EXPECT_EQ(parser.sources()[1].lost, 0U);
}

TEST(MavlinkParser, SequenceWrapIsNotAGap) {
  Encoder unit(1, 1);
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 600; ++i) append(stream, test::encode_frame(unit, msg::Heartbeat{}));
  Parser parser;
  EXPECT_EQ(test::parse_all(parser, stream).size(), 600U);
  EXPECT_EQ(parser.stats().sequence_gaps, 0U);
}

// A sender that sets the signed flag but sends no signature (or noise in which a header and its
// CRC match by chance): the 13 bytes after the CRC are not covered by it and may be the next frame.
TEST(MavlinkParser, FrameRightAfterASignedFrameWithoutItsSignatureIsKept) {
  Encoder encoder(3, 4);
  auto claims_signature = test::encode_frame(encoder, test::distinct_nonzero_message<msg::DriftlessBias>());
  claims_signature[2] = incompat_flag_signed;
  reseal(claims_signature, msg::DriftlessBias::info.crc_extra);
  std::vector<std::uint8_t> stream = claims_signature;
  Encoder unit(7, 1);
  append(stream, test::encode_frame(unit, msg::Heartbeat{}));

  Parser parser;
  const auto frames = test::parse_all(parser, stream);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_EQ(frames[0].message_id, msg::DriftlessBias::info.id);
  EXPECT_EQ(frames[1].message_id, msg::Heartbeat::info.id);
  EXPECT_EQ(frames[1].system_id, 7);
}

// The tester's case: ten header bytes of a zero-length HEARTBEAT claiming a signature, CRC right
// by chance. No MAVLink 2 sender writes a zero-length payload (the first byte is never truncated).
TEST(MavlinkParser, ZeroLengthSignedFrameDoesNotSwallowTheNextFrame) {
  std::vector<std::uint8_t> stream = {magic_v2, 0, incompat_flag_signed, 0, 0, 1, 1, 0, 0, 0, 0, 0};
  reseal(stream, msg::Heartbeat::info.crc_extra);
  Encoder unit(7, 1);
  append(stream, test::encode_frame(unit, test::distinct_nonzero_message<msg::DriftlessStatus>()));

  Parser parser;
  const auto frames = test::parse_all(parser, stream);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].message_id, msg::DriftlessStatus::info.id);
  EXPECT_EQ(frames[0].system_id, 7);
  EXPECT_EQ(parser.stats().length_errors, 1U);
}

// Gaps that straddle the 255 -> 0 wrap, and more lost frames in all than one byte counts.
TEST(MavlinkParser, SequenceGapsAcrossTheWrapAddUpBeyond255) {
  Encoder unit(1, 1);
  std::vector<std::uint8_t> stream;
  std::uint64_t expected_lost = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto frame = test::encode_frame(unit, msg::Heartbeat{});
    const bool lost = (i % 256) >= 250 || (i % 256) < 3 || i % 7 == 0;  // runs of 9 around every wrap
    if (lost && i > 0) {
      ++expected_lost;
    } else {
      append(stream, frame);
    }
  }
  Parser parser;
  test::parse_all(parser, stream);
  ASSERT_GT(expected_lost, 255U);
  EXPECT_EQ(parser.stats().sequence_gaps, expected_lost);
  ASSERT_EQ(parser.sources().size(), 1U);
  EXPECT_EQ(parser.sources()[0].lost, expected_lost);
}

TEST(MavlinkParser, ByteAtATimeEqualsWholeBuffer) {
  Encoder encoder(1, 1);
  std::vector<std::uint8_t> stream;
  append(stream, test::encode_frame(encoder, test::distinct_nonzero_message<msg::DriftlessStatus>()));
  append(stream, {0xFD, 0x00, 0xFE, 0x13});
  append(stream, test::encode_frame(encoder, test::distinct_nonzero_message<msg::HighresImu>()));
  Parser parser;
  std::size_t delivered = 0;
  for (const std::uint8_t byte : stream) parser.feed(byte, [&delivered](const Frame&) { ++delivered; });
  parser.finish([&delivered](const Frame&) { ++delivered; });
  EXPECT_EQ(delivered, 2U);
  EXPECT_EQ(parser.stats().bytes_dropped, 4U);
}

}  // namespace
}  // namespace driftless::mav

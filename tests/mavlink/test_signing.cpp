// MAVLink 2 message signing: the published signed frame, our encoder and parser against it, and
// the receiver's rules (bad signatures, replays, old streams).
//
// Source of the signed frame: the MAVLink project's Rust implementation, github.com/mavlink/rust-mavlink,
// mavlink/tests/signing.rs (HEARTBEAT_SIGNED: the HEARTBEAT of test_known_frames.cpp, link id 0,
// timestamp 2^48 - 1, signed with SECRET_KEY of mavlink/tests/test_shared/mod.rs).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/link_budget.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/mavlink/signing.hpp"
#include "mavlink_test_support.hpp"

namespace driftless::mav {
namespace {

constexpr SigningKey published_key{0x00, 0x01, 0xf2, 0xe3, 0xd4, 0xc5, 0xb6, 0xa7, 0x98, 0x00, 0x70,
                                   0x76, 0x34, 0x32, 0x00, 0x16, 0x22, 0x42, 0x00, 0xcc, 0xff, 0x7a,
                                   0x00, 0x52, 0x75, 0x73, 0x74, 0x00, 0x4d, 0x41, 0x56, 0xb3};
constexpr std::array<std::uint8_t, 34> published_signed_heartbeat{
    0xFD, 0x09, 0x01, 0x00, 0xEF, 0x01, 0x02, 0x00, 0x00, 0x00,  // header, signed flag
    0x05, 0x00, 0x00, 0x00, 0x02, 0x03, 0x59, 0x03, 0x03,        // payload
    0xC9, 0x8B,                                                  // CRC
    0x00, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,                    // link id, timestamp
    0x27, 0x18, 0xB1, 0x68, 0xCC, 0xF5};                         // signature

msg::Heartbeat published_heartbeat() {
  msg::Heartbeat heartbeat;
  heartbeat.custom_mode = 5;
  heartbeat.type = 2;
  heartbeat.autopilot = 3;
  heartbeat.base_mode = 0x59;
  heartbeat.system_status = static_cast<std::uint8_t>(MavState::standby);
  heartbeat.mavlink_version = 3;
  return heartbeat;
}

SigningKey other_key() {
  SigningKey key = published_key;
  key[5] ^= 0x40;
  return key;
}

std::vector<std::uint8_t> bytes_of(std::span<const std::uint8_t> s) { return {s.begin(), s.end()}; }

TEST(MavlinkSigning, SignatureOfThePublishedFrame) {
  const SignatureValue value =
      compute_signature(published_key, std::span<const std::uint8_t>(published_signed_heartbeat).first(21), 0,
                        max_signing_timestamp);
  EXPECT_EQ(value, (SignatureValue{0x27, 0x18, 0xB1, 0x68, 0xCC, 0xF5}));
}

TEST(MavlinkSigning, EncoderReproducesThePublishedSignedFrame) {
  Encoder encoder(1, 2);
  for (int i = 0; i < 239; ++i) ASSERT_FALSE(test::encode_frame(encoder, msg::Heartbeat{}).empty());
  encoder.enable_signing(published_key, 0, max_signing_timestamp);
  EXPECT_EQ(test::encode_frame(encoder, published_heartbeat()), bytes_of(published_signed_heartbeat));
}

TEST(MavlinkSigning, ParserWithTheKeyVerifiesThePublishedFrame) {
  Parser parser;
  parser.set_signing_key(published_key);
  const auto frames = test::parse_all(parser, published_signed_heartbeat);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_TRUE(frames[0].signature_verified);
  EXPECT_EQ(frames[0].signing_link_id, 0);
  EXPECT_EQ(frames[0].signing_timestamp, max_signing_timestamp);
  EXPECT_TRUE(*decode<msg::Heartbeat>(frames[0]) == published_heartbeat());
  EXPECT_EQ(parser.stats().bytes_dropped, 0U);
  ReplayGuard guard;
  EXPECT_EQ(judge_signature(frames[0], guard), SignatureVerdict::accepted);
}

TEST(MavlinkSigning, ParserWithoutAKeyDeliversButNeverVouches) {
  Parser parser;
  const auto frames = test::parse_all(parser, published_signed_heartbeat);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_FALSE(frames[0].signature_verified);
  ReplayGuard guard;
  EXPECT_EQ(judge_signature(frames[0], guard), SignatureVerdict::bad_signature);
}

TEST(MavlinkSigning, AnotherKeysFrameIsRefusedAndTheNextFrameStillArrives) {
  Parser parser;
  parser.set_signing_key(other_key());
  Encoder encoder(1, 2);
  encoder.enable_signing(other_key(), 0, 1000);
  std::vector<std::uint8_t> stream = bytes_of(published_signed_heartbeat);
  const std::vector<std::uint8_t> good = test::encode_frame(encoder, published_heartbeat());
  stream.insert(stream.end(), good.begin(), good.end());
  const auto frames = test::parse_all(parser, stream);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].signing_timestamp, 1000U);
  EXPECT_EQ(parser.stats().signature_errors, 1U);
}

// The case CRC-16 cannot catch: a frame damaged and its CRC made to match (by chance on a noisy
// link, or on purpose). The signature still refuses it.
TEST(MavlinkSigning, ADamagedFrameWithAMatchingCrcIsRefusedByItsSignature) {
  std::vector<std::uint8_t> frame = bytes_of(published_signed_heartbeat);
  frame[10] ^= 0x01;  // custom_mode 5 -> 4
  Crc16Mcrf4xx crc;
  crc.add(std::span<const std::uint8_t>(frame).subspan(1, 18));
  crc.add(msg::Heartbeat::info.crc_extra);
  frame[19] = static_cast<std::uint8_t>(crc.value() & 0xFF);
  frame[20] = static_cast<std::uint8_t>(crc.value() >> 8);

  Parser unsigned_reader;  // a reader without the key takes it
  ASSERT_EQ(test::parse_all(unsigned_reader, frame).size(), 1U);
  Parser parser;
  parser.set_signing_key(published_key);
  EXPECT_TRUE(test::parse_all(parser, frame).empty());
  EXPECT_EQ(parser.stats().signature_errors, 1U);
  EXPECT_EQ(parser.stats().crc_errors, 0U);
}

TEST(MavlinkSigning, TimestampsRiseStrictlyWhileTheClockStands) {
  Encoder encoder(1, 1);
  encoder.enable_signing(published_key, 7, 5000);
  Parser parser;
  parser.set_signing_key(published_key);
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 5; ++i) {
    const auto f = test::encode_frame(encoder, msg::Heartbeat{});
    stream.insert(stream.end(), f.begin(), f.end());
  }
  encoder.set_signing_time(100);  // a clock that went back does not take the timestamps back
  const auto late = test::encode_frame(encoder, msg::Heartbeat{});
  stream.insert(stream.end(), late.begin(), late.end());
  const auto frames = test::parse_all(parser, stream);
  ASSERT_EQ(frames.size(), 6U);
  ReplayGuard guard;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].signing_timestamp, 5000 + i);
    EXPECT_EQ(frames[i].signing_link_id, 7);
    EXPECT_EQ(judge_signature(frames[i], guard), SignatureVerdict::accepted);
  }
  EXPECT_EQ(judge_signature(frames[2], guard), SignatureVerdict::replayed);
}

TEST(MavlinkSigning, ReplayGuardFollowsTheSpecsRules) {
  constexpr std::uint64_t now = 1'000'000'000;
  ReplayGuard guard(now);
  EXPECT_EQ(guard.admit(1, 1, 0, now - new_stream_tolerance_ticks - 1), SignatureVerdict::too_old);
  EXPECT_EQ(guard.admit(1, 1, 0, now - new_stream_tolerance_ticks), SignatureVerdict::accepted);
  EXPECT_EQ(guard.admit(1, 1, 0, now - new_stream_tolerance_ticks), SignatureVerdict::replayed);
  EXPECT_EQ(guard.admit(1, 1, 1, now + 10), SignatureVerdict::accepted);  // another link: its own stream
  EXPECT_EQ(guard.local_timestamp(), now + 10);                              // follows the newest accepted
  EXPECT_EQ(guard.admit(1, 1, 0, now - 5), SignatureVerdict::accepted);     // its stream's newer one
  // A full table gives way to the stream heard from least recently; its old frames stay refused.
  for (std::uint8_t link = 2; link < 2 + ReplayGuard::max_streams; ++link)
    EXPECT_EQ(guard.admit(2, 1, link, now + 100 + link), SignatureVerdict::accepted);
  EXPECT_EQ(guard.admit(1, 1, 1, now + 10), SignatureVerdict::replayed);  // evicted, not forgotten
  EXPECT_EQ(guard.admit(1, 1, 1, now + 200), SignatureVerdict::accepted);
}

TEST(MavlinkSigning, UnsignedFramesAreJudgedUnsigned) {
  Encoder encoder(1, 1);
  Parser parser;
  parser.set_signing_key(published_key);
  const auto frames = test::parse_all(parser, test::encode_frame(encoder, msg::Heartbeat{}));
  ASSERT_EQ(frames.size(), 1U);
  ReplayGuard guard;
  EXPECT_EQ(judge_signature(frames[0], guard), SignatureVerdict::unsigned_frame);
}

TEST(MavlinkSigning, KeyTextIsSixtyFourHexDigits) {
  const auto key = parse_signing_key_hex(" 0001f2e3d4c5b6a798007076343200162242 00ccff7a0052757374004d4156b3\n");
  EXPECT_FALSE(key.has_value());  // a space inside is not white space around it
  const auto good = parse_signing_key_hex("0001F2E3D4C5B6A798007076343200162242 00ccff7a0052757374004d4156b3");
  EXPECT_FALSE(good.has_value());
  const auto exact = parse_signing_key_hex("\t0001F2E3D4C5B6A79800707634320016224200ccff7a0052757374004d4156b3 \n");
  ASSERT_TRUE(exact.has_value());
  EXPECT_EQ(*exact, published_key);
  EXPECT_FALSE(parse_signing_key_hex(std::string(64, '0')).has_value());  // what an unset key looks like
  EXPECT_FALSE(parse_signing_key_hex(std::string(63, 'a')).has_value());
  EXPECT_FALSE(parse_signing_key_hex(std::string(63, 'a') + "g").has_value());
}

TEST(MavlinkSigning, TimestampEpochIsTheFirstOf2015) {
  EXPECT_EQ(signing_timestamp_from_unix_usec(1'420'070'400'000'000), 0U);
  EXPECT_EQ(signing_timestamp_from_unix_usec(1'420'070'401'000'000), 100'000U);
  EXPECT_EQ(signing_timestamp_from_unix_usec(5), 0U);
  EXPECT_EQ(signing_timestamp_from_unix_usec(~std::uint64_t{0}), max_signing_timestamp);
}

TEST(MavlinkSigning, SignedStreamsCostThirteenBytesAFrameInTheBudget) {
  EXPECT_EQ(worst_case_frame_bytes(msg::HighresImu::info, true), worst_case_frame_bytes(msg::HighresImu::info) + 13);
  const std::array<Stream, 1> plain{{{&msg::HighresImu::info, 100.0, false}}};
  const std::array<Stream, 1> signed_stream{{{&msg::HighresImu::info, 100.0, true}}};
  EXPECT_DOUBLE_EQ(evaluate_link(signed_stream, 115200).load_bytes_per_s - evaluate_link(plain, 115200).load_bytes_per_s,
                   1300.0);
}

}  // namespace
}  // namespace driftless::mav

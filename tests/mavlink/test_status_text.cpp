// STATUSTEXT chunking: what the unit splits, the laptop puts together, over the wire and with
// chunks lost, repeated or cut.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/mavlink/status_text.hpp"
#include "mavlink_test_support.hpp"

namespace driftless::mav {
namespace {

struct Received {
  MavSeverity severity;
  std::string text;
  bool complete;
};

std::vector<msg::Statustext> chunks_of(std::string_view text, std::uint16_t id = 7) {
  std::vector<msg::Statustext> out;
  status_text_chunks(MavSeverity::critical, text, id, [&](const msg::Statustext& m) { out.push_back(m); });
  return out;
}

std::vector<Received> assemble(const std::vector<msg::Statustext>& chunks) {
  std::vector<Received> out;
  StatusTextAssembler assembler;
  const auto keep = [&](const StatusText& t) { out.push_back({t.severity, std::string(t.text), t.complete}); };
  for (const msg::Statustext& m : chunks) assembler.add(m, keep);
  assembler.finish(keep);
  return out;
}

std::string text_of_length(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s.push_back(static_cast<char>('a' + i % 26));
  return s;
}

TEST(MavlinkStatusText, AShortTextIsOneFrameWithIdZero) {
  for (const std::size_t n : {0u, 1u, 49u, 50u}) {
    const std::vector<msg::Statustext> chunks = chunks_of(text_of_length(n));
    ASSERT_EQ(chunks.size(), 1u) << n;
    EXPECT_EQ(chunks[0].id, 0u);
    EXPECT_EQ(chunks[0].severity, static_cast<std::uint8_t>(MavSeverity::critical));
    const std::vector<Received> got = assemble(chunks);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].text, text_of_length(n));
    EXPECT_TRUE(got[0].complete);
  }
}

TEST(MavlinkStatusText, ALongTextGoesInChunksThatEndWithANull) {
  for (const std::size_t n : {51u, 99u, 100u, 180u, 250u}) {
    const std::vector<msg::Statustext> chunks = chunks_of(text_of_length(n));
    // An exact multiple of 50 needs one more, empty, chunk to carry the null.
    ASSERT_EQ(chunks.size(), n / 50 + 1) << n;
    for (std::size_t k = 0; k < chunks.size(); ++k) {
      EXPECT_EQ(chunks[k].id, 7u);
      EXPECT_EQ(chunks[k].chunk_seq, k);
    }
    EXPECT_EQ(chunks.back().text.back(), '\0');
    const std::vector<Received> got = assemble(chunks);
    ASSERT_EQ(got.size(), 1u) << n;
    EXPECT_EQ(got[0].text, text_of_length(n));
    EXPECT_TRUE(got[0].complete);
  }
}

TEST(MavlinkStatusText, ThroughTheEncoderAndParser) {
  const std::string text = "sensor 2 (MPU6050 at I2C address 0x69) did not start: no answer (WHO_AM_I read 0x00, "
                           "expected 0x68). Check its wiring and power.";
  Encoder encoder(1, 200);
  std::vector<std::uint8_t> bytes;
  status_text_chunks(MavSeverity::error, text, 3, [&](const msg::Statustext& m) {
    const std::vector<std::uint8_t> frame = test::encode_frame(encoder, m);
    bytes.insert(bytes.end(), frame.begin(), frame.end());
  });
  Parser parser;
  std::vector<msg::Statustext> received;
  for (const Frame& f : test::parse_all(parser, bytes)) {
    const auto m = decode<msg::Statustext>(f);
    ASSERT_TRUE(m.has_value());
    received.push_back(*m);
  }
  ASSERT_EQ(received.size(), 3u);
  const std::vector<Received> got = assemble(received);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].severity, MavSeverity::error);
  EXPECT_EQ(got[0].text, text);
  EXPECT_TRUE(got[0].complete);
}

TEST(MavlinkStatusText, ALostChunkIsDeliveredMarkedIncomplete) {
  std::vector<msg::Statustext> chunks = chunks_of(text_of_length(140));
  ASSERT_EQ(chunks.size(), 3u);
  chunks.erase(chunks.begin() + 1);
  const std::vector<Received> got = assemble(chunks);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].complete);
  EXPECT_EQ(got[0].text, text_of_length(140).substr(0, 50) + text_of_length(140).substr(100));
}

TEST(MavlinkStatusText, ALostLastChunkIsDeliveredWhenTheNextTextStartsOrTheStreamEnds) {
  std::vector<msg::Statustext> first = chunks_of(text_of_length(120), 1);
  first.pop_back();
  std::vector<msg::Statustext> stream = first;
  const std::vector<msg::Statustext> second = chunks_of("next", 2);
  stream.insert(stream.end(), second.begin(), second.end());
  std::vector<Received> got = assemble(stream);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_FALSE(got[0].complete);
  EXPECT_EQ(got[0].text, text_of_length(100));
  EXPECT_EQ(got[1].text, "next");
  EXPECT_TRUE(got[1].complete);

  got = assemble(first);  // the stream ends instead
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].complete);
}

TEST(MavlinkStatusText, ARepeatedChunkIsIgnoredAndTooLongATextIsCut) {
  std::vector<msg::Statustext> chunks = chunks_of(text_of_length(120));
  chunks.insert(chunks.begin() + 1, chunks[0]);
  std::vector<Received> got = assemble(chunks);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].complete);
  EXPECT_EQ(got[0].text, text_of_length(120));

  // The sender leaves out what lies beyond kStatusTextMaxLength; a hostile sender that goes on is
  // cut by the receiver and marked.
  EXPECT_EQ(chunks_of(text_of_length(5000)).size(), kStatusTextMaxChunks);
  std::vector<msg::Statustext> endless;
  msg::Statustext m;
  m.id = 9;
  m.text.fill('x');
  for (int k = 0; k < 40; ++k) {
    m.chunk_seq = static_cast<std::uint8_t>(k);
    endless.push_back(m);
  }
  m.chunk_seq = 40;
  m.text.fill('\0');
  endless.push_back(m);
  got = assemble(endless);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].complete);
  EXPECT_EQ(got[0].text.size(), kStatusTextMaxChunks * kStatusTextChunkLength);
}

}  // namespace
}  // namespace driftless::mav

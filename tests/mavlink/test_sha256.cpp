// The project's SHA-256 (MAVLink signing, on the host and the microcontroller) against the FIPS
// 180-4 examples and against nettle on every length across the block and padding boundaries.
#include <nettle/sha2.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "driftless/mavlink/sha256.hpp"

namespace driftless::mav {
namespace {

std::string hex(const Sha256::Digest& digest) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text;
  for (const std::uint8_t b : digest) {
    text += kDigits[b >> 4];
    text += kDigits[b & 0xF];
  }
  return text;
}

Sha256::Digest of(const std::string& text) {
  Sha256 sha;
  sha.update(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  return sha.finish();
}

Sha256::Digest by_nettle(const std::vector<std::uint8_t>& bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), bytes.data());
  Sha256::Digest digest{};
  sha256_digest(&ctx, digest.size(), digest.data());
  return digest;
}

TEST(MavlinkSha256, FipsExamples) {
  EXPECT_EQ(hex(of("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex(of("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex(of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 million;
  const std::string thousand(1000, 'a');
  for (int i = 0; i < 1000; ++i) million.update(std::span(reinterpret_cast<const std::uint8_t*>(thousand.data()), thousand.size()));
  EXPECT_EQ(hex(million.finish()), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(MavlinkSha256, AgreesWithNettleOnEveryLengthAndSplit) {
  std::vector<std::uint8_t> bytes;
  std::uint32_t state = 12345;
  for (std::size_t length = 0; length <= 300; ++length) {
    bytes.resize(length);
    for (std::uint8_t& b : bytes) {
      state = state * 1664525u + 1013904223u;
      b = static_cast<std::uint8_t>(state >> 24);
    }
    const Sha256::Digest expected = by_nettle(bytes);
    Sha256 whole;
    whole.update(bytes);
    ASSERT_EQ(hex(whole.finish()), hex(expected)) << "length " << length;
    // Fed in two pieces split anywhere, and after a reset, the digest is the same.
    const std::size_t split = length == 0 ? 0 : state % (length + 1);
    Sha256 pieces;
    pieces.update(std::span(bytes).first(split));
    pieces.update(std::span(bytes).subspan(split));
    ASSERT_EQ(hex(pieces.finish()), hex(expected)) << "length " << length << " split at " << split;
    pieces.reset();
    pieces.update(bytes);
    ASSERT_EQ(hex(pieces.finish()), hex(expected)) << "length " << length << " after reset";
  }
}

}  // namespace
}  // namespace driftless::mav

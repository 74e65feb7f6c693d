#pragma once
// SHA-256 (FIPS 180-4) with its state in the caller's object: no heap, no I/O. MAVLink signing
// needs it on the microcontroller, where no packaged library provides one; the host signs with the
// same code, and tests/mavlink checks it against nettle and the FIPS examples.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace driftless::mav {

class Sha256 {
 public:
  static constexpr std::size_t digest_length = 32;
  using Digest = std::array<std::uint8_t, digest_length>;

  Sha256() { reset(); }
  void reset();
  void update(std::span<const std::uint8_t> bytes);
  // The digest of everything updated since the last reset; the object must be reset before reuse.
  [[nodiscard]] Digest finish();

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_{};
  std::array<std::uint8_t, 64> block_{};
  std::size_t block_used_ = 0;
  std::uint64_t total_bytes_ = 0;
};

}  // namespace driftless::mav

#pragma once
// Little-endian field access for MAVLink payloads (and any other byte buffer the unit writes, such
// as the calibration page), independent of the host byte order.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

namespace driftless::mav {

inline constexpr std::size_t max_payload_length = 255;

// Payloads are always handled in a full-size, zero-initialised buffer: packing writes every field,
// and a truncated payload read into it is zero-extended as the spec requires.
using PayloadBuffer = std::array<std::uint8_t, max_payload_length>;

namespace wire {

template <typename T>
using unsigned_of_size_t =
    std::conditional_t<sizeof(T) == 1, std::uint8_t,
                       std::conditional_t<sizeof(T) == 2, std::uint16_t,
                                          std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

template <typename T>
constexpr void put_le(std::span<std::uint8_t> out, std::size_t offset, T value) {
  static_assert(std::is_arithmetic_v<T>);
  using U = unsigned_of_size_t<T>;
  U bits = std::bit_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out[offset + i] = static_cast<std::uint8_t>(bits & 0xFFU);
    if constexpr (sizeof(T) > 1) bits = static_cast<U>(bits >> 8);
  }
}

template <typename T>
[[nodiscard]] constexpr T get_le(std::span<const std::uint8_t> in, std::size_t offset) {
  static_assert(std::is_arithmetic_v<T>);
  using U = unsigned_of_size_t<T>;
  U bits = 0;
  for (std::size_t i = sizeof(T); i-- > 0;) {
    if constexpr (sizeof(T) > 1) bits = static_cast<U>(bits << 8);
    bits = static_cast<U>(bits | in[offset + i]);
  }
  return std::bit_cast<T>(bits);
}

}  // namespace wire
}  // namespace driftless::mav

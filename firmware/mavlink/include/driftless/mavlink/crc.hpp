#pragma once
// CRC-16/MCRF4XX (the "X.25" checksum of the MAVLink spec) and the CRC_EXTRA seed derived from a
// message definition. Header-only and constexpr so that the code generator, the generated
// header (static_assert) and the runtime parser all use the one routine.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace driftless::mav {

// Polynomial 0x1021 reflected, initial value 0xFFFF, no final XOR: the byte-wise form from the
// MAVLink checksum documentation.
class Crc16Mcrf4xx {
 public:
  static constexpr std::uint16_t initial_value = 0xFFFF;

  constexpr void add(std::uint8_t byte) {
    std::uint8_t tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(value_ & 0xFF));
    tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4));
    value_ = static_cast<std::uint16_t>((value_ >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
  }
  constexpr void add(std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t b : bytes) add(b);
  }
  constexpr void add(std::string_view text) {
    for (const char c : text) add(static_cast<std::uint8_t>(c));
  }
  [[nodiscard]] constexpr std::uint16_t value() const { return value_; }

 private:
  std::uint16_t value_ = initial_value;
};

[[nodiscard]] constexpr std::uint16_t crc16_mcrf4xx(std::span<const std::uint8_t> bytes) {
  Crc16Mcrf4xx crc;
  crc.add(bytes);
  return crc.value();
}

// One non-extension field as it enters CRC_EXTRA: the XML element type without array suffix
// ("uint8_t_mavlink_version" counts as "uint8_t"), the field name, and the array length (0 for a
// scalar).
struct FieldSignature {
  std::string_view type;
  std::string_view name;
  std::uint8_t array_length;
};

// CRC_EXTRA per the serialization spec: CRC over "NAME " then, for each base field in wire order,
// "type " "name " and (arrays only) the length byte; the seed is low byte XOR high byte.
[[nodiscard]] constexpr std::uint8_t compute_crc_extra(std::string_view message_name,
                                                       std::span<const FieldSignature> wire_order_base_fields) {
  Crc16Mcrf4xx crc;
  crc.add(message_name);
  crc.add(std::string_view{" "});
  for (const FieldSignature& field : wire_order_base_fields) {
    crc.add(field.type);
    crc.add(std::string_view{" "});
    crc.add(field.name);
    crc.add(std::string_view{" "});
    if (field.array_length != 0) crc.add(field.array_length);
  }
  const std::uint16_t v = crc.value();
  return static_cast<std::uint8_t>((v & 0xFF) ^ (v >> 8));
}

}  // namespace driftless::mav

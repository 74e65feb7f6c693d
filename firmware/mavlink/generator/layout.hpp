#pragma once
// Wire layout of messages (field order, offsets, lengths, CRC_EXTRA) and resolved enum values.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "definitions.hpp"

namespace driftless::mavgen {

struct WireField {
  const FieldDef* def;
  std::size_t element_size;
  std::size_t offset;
  std::string cpp_element_type;
  [[nodiscard]] std::size_t element_count() const { return def->array_length == 0 ? 1 : def->array_length; }
  [[nodiscard]] std::size_t wire_length() const { return element_size * element_count(); }
};

struct MessageLayout {
  const MessageDef* def;
  std::vector<WireField> wire_order;  // base fields sorted by element size (stable), then extensions
  std::size_t base_field_count;
  std::size_t min_payload_length;
  std::size_t max_payload_length;
  std::uint8_t crc_extra;
};

struct ResolvedEntry {
  const EnumEntryDef* def;
  std::uint64_t value;
};

struct ResolvedEnum {
  const EnumDef* def;
  std::vector<ResolvedEntry> entries;
  std::size_t underlying_size;  // bytes of the smallest unsigned type holding every value
};

struct Layout {
  std::vector<MessageLayout> messages;  // sorted by id
  std::vector<ResolvedEnum> enums;      // sorted by name
  unsigned mavlink_version;
};

// Validates the definitions and computes the layout. Throws std::runtime_error naming the
// offending definition (duplicate ids or names, unknown types, oversize payloads, ...).
Layout compute_layout(const Definitions& definitions);

}  // namespace driftless::mavgen

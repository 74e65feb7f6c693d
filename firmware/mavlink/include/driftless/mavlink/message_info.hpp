#pragma once
// What the framing layer needs to know about a message: enough to check a frame's length and CRC
// without knowing its fields. The generated dialect header provides a table of these sorted by id.
#include <algorithm>
#include <cstdint>
#include <span>
#include <string_view>

namespace driftless::mav {

struct MessageInfo {
  std::uint32_t id;
  std::string_view name;
  std::uint8_t crc_extra;
  std::uint8_t min_payload_length;  // base fields only (what a MAVLink 1 frame carries)
  std::uint8_t max_payload_length;  // base fields plus MAVLink 2 extensions
};

// Binary search: the table must be sorted by id (the generator emits it that way).
[[nodiscard]] constexpr const MessageInfo* find_message(std::span<const MessageInfo> table, std::uint32_t id) {
  const auto it = std::lower_bound(table.begin(), table.end(), id,
                                    [](const MessageInfo& info, std::uint32_t key) { return info.id < key; });
  if (it == table.end() || it->id != id) return nullptr;
  return &*it;
}

}  // namespace driftless::mav

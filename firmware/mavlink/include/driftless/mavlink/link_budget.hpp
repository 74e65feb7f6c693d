#pragma once
// Does a set of message streams fit a serial link? Frames are counted at their full, untruncated
// length (the worst case, as zero truncation depends on the data) and bytes at 10 bits each
// (8N1: start bit, 8 data bits, stop bit). Heap-free: the unit asks it on every rate command.
#include <cstddef>
#include <cstdint>
#include <span>

#include "driftless/mavlink/message_info.hpp"

namespace driftless::mav {

inline constexpr double bits_per_byte_8n1 = 10.0;

struct Stream {
  const MessageInfo* message;
  double rate_hz;
  bool is_signed = false;  // 13 more bytes per frame
};

struct LinkBudget {
  double load_bytes_per_s = 0.0;
  double capacity_bytes_per_s = 0.0;
  double utilisation = 0.0;  // load / capacity
  bool fits = false;         // load within capacity * max_utilisation
  // Factor by which every rate could be multiplied (below 1: must be divided) to just fit.
  double rate_scale_to_fit = 0.0;
};

// Worst-case bytes of one MAVLink 2 frame of the message.
[[nodiscard]] std::size_t worst_case_frame_bytes(const MessageInfo& message, bool is_signed = false);

// max_utilisation leaves headroom for the receive direction's ACKs, retries and clock mismatch;
// 1.0 means the link may be filled completely.
[[nodiscard]] LinkBudget evaluate_link(std::span<const Stream> streams, std::uint32_t baud_rate,
                                       double max_utilisation = 0.9);

// Highest rate of stream `index` that still fits while the other streams keep their rates
// (0 if the others alone do not fit).
[[nodiscard]] double max_rate_hz(std::span<const Stream> streams, std::size_t index, std::uint32_t baud_rate,
                                 double max_utilisation = 0.9);

// Worst-case bytes per second of one stream.
[[nodiscard]] double stream_bytes_per_s(const Stream& stream);

}  // namespace driftless::mav

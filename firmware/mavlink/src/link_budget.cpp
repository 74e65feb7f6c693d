#include "driftless/mavlink/link_budget.hpp"

#include <algorithm>

#include "driftless/mavlink/frame.hpp"

namespace driftless::mav {

double stream_bytes_per_s(const Stream& stream) {
  if (stream.message == nullptr || stream.rate_hz <= 0.0) return 0.0;
  return static_cast<double>(worst_case_frame_bytes(*stream.message, stream.is_signed)) * stream.rate_hz;
}

std::size_t worst_case_frame_bytes(const MessageInfo& message, bool is_signed) {
  return frame_length_v2(message.max_payload_length, is_signed);
}

LinkBudget evaluate_link(std::span<const Stream> streams, std::uint32_t baud_rate, double max_utilisation) {
  LinkBudget budget;
  for (const Stream& stream : streams) budget.load_bytes_per_s += stream_bytes_per_s(stream);
  budget.capacity_bytes_per_s = static_cast<double>(baud_rate) / bits_per_byte_8n1;
  const double usable = budget.capacity_bytes_per_s * std::clamp(max_utilisation, 0.0, 1.0);
  budget.utilisation = budget.capacity_bytes_per_s > 0.0 ? budget.load_bytes_per_s / budget.capacity_bytes_per_s : 0.0;
  budget.fits = budget.load_bytes_per_s <= usable && usable > 0.0;
  budget.rate_scale_to_fit = budget.load_bytes_per_s > 0.0 ? usable / budget.load_bytes_per_s : 0.0;
  return budget;
}

double max_rate_hz(std::span<const Stream> streams, std::size_t index, std::uint32_t baud_rate,
                   double max_utilisation) {
  if (index >= streams.size() || streams[index].message == nullptr) return 0.0;
  double others = 0.0;
  for (std::size_t i = 0; i < streams.size(); ++i) {
    if (i != index) others += stream_bytes_per_s(streams[i]);
  }
  const double usable = static_cast<double>(baud_rate) / bits_per_byte_8n1 * std::clamp(max_utilisation, 0.0, 1.0);
  const double spare = usable - others;
  if (spare <= 0.0) return 0.0;
  return spare / static_cast<double>(worst_case_frame_bytes(*streams[index].message, streams[index].is_signed));
}

}  // namespace driftless::mav

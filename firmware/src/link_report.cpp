#include "driftless/firmware/link_report.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace driftless::fw {

std::string describe_link_budget(std::span<const mav::Stream> streams, std::uint32_t baud_rate, double max_utilisation) {
  const mav::LinkBudget budget = mav::evaluate_link(streams, baud_rate, max_utilisation);
  std::string text;
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const mav::Stream& s = streams[i];
    if (s.message == nullptr) continue;
    text += fmt::format("  {:<22} {:7.1f} Hz x {:3d} B = {:8.0f} B/s (alone up to {:.1f} Hz)\n", s.message->name,
                        s.rate_hz, mav::worst_case_frame_bytes(*s.message, s.is_signed), mav::stream_bytes_per_s(s),
                        mav::max_rate_hz(streams, i, baud_rate, max_utilisation));
  }
  text += fmt::format("  total {:.0f} B/s of {:.0f} B/s at {} baud ({:.0f}% used, limit {:.0f}%): ",
                      budget.load_bytes_per_s, budget.capacity_bytes_per_s, baud_rate, 100.0 * budget.utilisation,
                      100.0 * max_utilisation);
  if (budget.fits) {
    text += "fits\n";
  } else {
    text += fmt::format("does not fit; divide every rate by {:.2f}, or use at least {:.0f} baud\n",
                        budget.rate_scale_to_fit > 0.0 ? 1.0 / budget.rate_scale_to_fit : 0.0,
                        budget.load_bytes_per_s * mav::bits_per_byte_8n1 / std::max(max_utilisation, 1e-9));
  }
  return text;
}

}  // namespace driftless::fw

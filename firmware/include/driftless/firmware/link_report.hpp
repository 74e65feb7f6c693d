#pragma once
// The link budget in words, for refusing a configuration before anything starts. It allocates, so
// it is for start-up only; the running loop asks link_fits() (stream_publisher.hpp).
#include <cstdint>
#include <span>
#include <string>

#include "driftless/mavlink/link_budget.hpp"

namespace driftless::fw {

// One line per stream and a verdict that says what would fit.
[[nodiscard]] std::string describe_link_budget(std::span<const mav::Stream> streams, std::uint32_t baud_rate,
                                               double max_utilisation = 0.9);

}  // namespace driftless::fw

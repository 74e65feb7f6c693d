#pragma once
// The estimator's output flags a person watching should notice, by name, for the terminal line
// and the live page alike.
#include <cstdint>
#include <string>

namespace driftless::recv {

// "DEGRADED,SERVO-FAULT", or "ok" when none of the notable flags is set.
[[nodiscard]] std::string notable_flag_names(std::uint16_t flags);

}  // namespace driftless::recv

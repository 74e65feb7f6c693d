#include "driftless/hal/linux/gpiod_edge_input.hpp"

namespace driftless::hal::linux_dev {

ConvertedTimestamp event_time_to_monotonic(TimeNs event_ns, TimeNs monotonic_now, TimeNs realtime_now) {
  const auto distance = [](TimeNs a, TimeNs b) { return a > b ? a - b : b - a; };
  if (distance(event_ns, monotonic_now) <= distance(event_ns, realtime_now)) {
    return {event_ns, EventClock::monotonic};
  }
  // Same instant on the other clock: shift by the offset between the clocks right now.
  return {event_ns - (realtime_now - monotonic_now), EventClock::realtime};
}

std::string_view to_string(EventClock clock) {
  switch (clock) {
    case EventClock::unknown: return "unknown (no event yet)";
    case EventClock::monotonic: return "CLOCK_MONOTONIC";
    case EventClock::realtime: return "CLOCK_REALTIME (converted)";
  }
  return "unknown";
}

}  // namespace driftless::hal::linux_dev

#pragma once
// A monotonic clock in integer nanoseconds. On Linux this is CLOCK_MONOTONIC; in the simulated
// unit sleeping advances virtual time and steps the world, so nothing waits on the wall clock.
#include <cstdint>

namespace driftless::hal {

using TimeNs = std::int64_t;

constexpr TimeNs kNsPerSecond = 1'000'000'000;
constexpr double to_seconds(TimeNs t) { return static_cast<double>(t) * 1e-9; }
// Beyond ±292 years (and for infinity) the conversion to int64 would be undefined; it saturates
// instead. NaN gives 0: the inputs are checked where a person types them, this only keeps the
// arithmetic defined.
constexpr TimeNs from_seconds(double s) {
  constexpr double kLimitS = 9.2e9;  // just inside INT64_MAX ns
  if (!(s == s)) return 0;
  if (s >= kLimitS) return INT64_MAX;
  if (s <= -kLimitS) return INT64_MIN;
  return static_cast<TimeNs>(s * 1e9 + (s >= 0 ? 0.5 : -0.5));
}
// start + seconds, or INT64_MAX when that is past the end of the clock.
constexpr TimeNs deadline_after(TimeNs start, double seconds) {
  const TimeNs span = from_seconds(seconds);
  return span > 0 && start > INT64_MAX - span ? INT64_MAX : start + span;
}

class MonotonicClock {
 public:
  virtual ~MonotonicClock() = default;
  virtual TimeNs now() = 0;
  // Returns at or after `deadline`; returns at once when the deadline has passed.
  virtual void sleep_until(TimeNs deadline) = 0;
};

}  // namespace driftless::hal

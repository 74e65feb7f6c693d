#include <gtest/gtest.h>

#include "driftless/hal/linux/gpiod_edge_input.hpp"

namespace driftless::hal::linux_dev {
namespace {

constexpr TimeNs kMono = 5'000 * kNsPerSecond;                     // 83 min after boot
constexpr TimeNs kReal = 1'765'000'000LL * kNsPerSecond + 123'456;  // late 2025

TEST(HardwareGpioTimestamp, MonotonicStampPassesThrough) {
  const auto c = event_time_to_monotonic(kMono - 2'000'000, kMono, kReal);
  EXPECT_EQ(c.clock, EventClock::monotonic);
  EXPECT_EQ(c.monotonic_ns, kMono - 2'000'000);
}

TEST(HardwareGpioTimestamp, RealtimeStampFromOldKernelsIsShiftedToMonotonic) {
  const auto c = event_time_to_monotonic(kReal - 2'000'000, kMono, kReal);
  EXPECT_EQ(c.clock, EventClock::realtime);
  EXPECT_EQ(c.monotonic_ns, kMono - 2'000'000);
}

TEST(HardwareGpioOpen, MissingChipListsWhatGpiodetectWouldShow) {
  std::string error;
  EXPECT_EQ(GpiodEdgeInput::open("no-such-chip-label", "INT1", Edge::rising, "driftless-test", error), nullptr);
  EXPECT_NE(error.find("no-such-chip-label"), std::string::npos) << error;
}

}  // namespace
}  // namespace driftless::hal::linux_dev

// The sampling-instant filter against a chip whose true instants are known: evenly spaced at its
// own period, read at another, with samples lost between reads as data-ready mode loses them.
#include <gtest/gtest.h>

#include <algorithm>

#include "driftless/firmware/sample_clock.hpp"

namespace driftless::test {
namespace {

constexpr hal::TimeNs kPeriod = 5'000'000;

// A chip 0.13 % fast read once per nominal period, every fourth read ~100 us late (the other
// chip's register check before it), as the lab unit of issue 15: each read returns the newest
// sample, so one is overwritten whenever two fall between reads.
// A data-ready read cannot say when within the last read interval its sample was taken, so that
// interval is all the estimate can promise; before the lower bound it ran off without limit.
TEST(FirmwareSampleClock, LostSamplesLeaveTheEstimateWithinOneReadInterval) {
  const double chip_period = static_cast<double>(kPeriod) / 1.0013;
  fw::SampleClock clock(kPeriod);
  hal::TimeNs previous_read = 0;
  long long last_index = -1;
  constexpr hal::TimeNs kLongestReadInterval = kPeriod + 97'000;
  hal::TimeNs largest_error = 0;
  int lost = 0;
  for (int read = 1; read <= 200 * 120; ++read) {
    const hal::TimeNs read_at = static_cast<hal::TimeNs>(read) * kPeriod + (read % 4 == 0 ? 97'000 : 0);
    const auto newest = static_cast<long long>(static_cast<double>(read_at) / chip_period);
    if (newest <= last_index) {  // nothing new since the last read
      previous_read = read_at;
      continue;
    }
    lost += static_cast<int>(newest - last_index - 1);
    last_index = newest;
    const auto truth = static_cast<hal::TimeNs>(static_cast<double>(newest) * chip_period);
    const hal::TimeNs stamp = clock.stamp(read_at, previous_read);
    previous_read = read_at;
    const hal::TimeNs error = stamp > truth ? stamp - truth : truth - stamp;
    if (read > 10) largest_error = std::max(largest_error, error);
  }
  ASSERT_GT(lost, 100);  // the case that broke: a gap every second or so
  EXPECT_LE(largest_error, kLongestReadInterval) << "the estimate drifted away from the chip's instants";
}

// Without gaps nothing changes: the estimate rides just above the true instant however the
// bound flips between just-before and just-after the read.
TEST(FirmwareSampleClock, WithoutGapsTheLowerBoundNeverDecides) {
  fw::SampleClock with_bound(kPeriod);
  fw::SampleClock without_bound(kPeriod);
  const double chip_period = static_cast<double>(kPeriod) * 1.0007;
  for (int k = 1; k <= 20'000; ++k) {
    const auto truth = static_cast<hal::TimeNs>(static_cast<double>(k) * chip_period);
    const hal::TimeNs read_at = (truth / kPeriod + 1) * kPeriod;  // the next read after it
    const hal::TimeNs previous_read = read_at - kPeriod;
    ASSERT_EQ(with_bound.stamp(read_at, previous_read), without_bound.stamp(read_at)) << "sample " << k;
  }
}

// A clock that steps moves the bound by the step: back, a sample would be read before it was
// taken; ahead (FIFO reads, where a stall keeps its samples), seconds past an estimate that only
// creeps. Either is reported once with its size and the estimate starts again from the bound.
TEST(FirmwareSampleClock, AClockStepIsReportedOnceAndTheEstimateFollowsTheBound) {
  for (const hal::TimeNs jump : {hal::TimeNs{-1'000'000'000}, hal::TimeNs{1'000'000'000}}) {
    fw::SampleClock clock(kPeriod);
    hal::TimeNs t = 10'000'000'000;
    for (int k = 0; k < 100; ++k) {
      t += kPeriod;
      (void)clock.stamp(t + 200'000);
      EXPECT_EQ(clock.clock_step(), 0);
    }
    t += kPeriod;
    const hal::TimeNs stamp = clock.stamp(t + jump + 200'000);
    EXPECT_NEAR(static_cast<double>(clock.clock_step()), static_cast<double>(jump), 2.0 * kPeriod);
    EXPECT_EQ(stamp, t + jump + 200'000);
    t += kPeriod;
    (void)clock.stamp(t + jump + 200'000);
    EXPECT_EQ(clock.clock_step(), 0) << "reported once";
  }
  // 0.3 s ahead may be a chip that produced nothing for a while: crept up on, not a step.
  fw::SampleClock fifo(kPeriod);
  for (int k = 1; k <= 100; ++k) (void)fifo.stamp(k * kPeriod);
  (void)fifo.stamp(101 * kPeriod + 300'000'000);
  EXPECT_EQ(fifo.clock_step(), 0);
  // Burst reads: a bound far ahead may be samples lost in a stall, not a step.
  fw::SampleClock burst(kPeriod);
  burst.detect_forward_steps(false);
  for (int k = 1; k <= 100; ++k) (void)burst.stamp(k * kPeriod);
  (void)burst.stamp(101 * kPeriod + 1'000'000'000);
  EXPECT_EQ(burst.clock_step(), 0);
  (void)burst.stamp(kPeriod);  // but never back
  EXPECT_NE(burst.clock_step(), 0);
}

}  // namespace
}  // namespace driftless::test

// Pairing that has failed is reported as failed, whatever made the time stamps disagree.
#include <gtest/gtest.h>

#include "driftless/firmware/sample_pairer.hpp"

namespace driftless::test {
namespace {

constexpr hal::TimeNs kPeriod = 5'000'000;

drv::ImuSample at(hal::TimeNs t) {
  drv::ImuSample s;
  s.timestamp = t;
  return s;
}

// Issue 13: to be interpolated back to sensor 1's instant, sensor 2's half must be the sample it
// took next; without alignment, the nearest either way, as before.
TEST(FirmwareSamplePairer, SensorTwosHalfIsTheNextSampleWhenAlignedElseTheNearest) {
  for (const hal::TimeNs lead : {hal::TimeNs{800'000}, hal::TimeNs{1'500'000}, hal::TimeNs{2'400'000}}) {
    for (const bool aligned : {true, false}) {
      fw::SamplePairer pairer(kPeriod, aligned);
      // Sensor 2 samples `lead` before each of sensor 1's instants.
      for (hal::TimeNs k = 1; k <= 20; ++k) {
        pairer.push(0, at(k * kPeriod));
        pairer.push(1, at(k * kPeriod - lead));
      }
      fw::SamplePair pair;
      int pairs = 0;
      while (pairer.pop(pair)) {
        const hal::TimeNs offset = pair.sensor[1].timestamp - pair.sensor[0].timestamp;
        EXPECT_EQ(offset, aligned ? kPeriod - lead : -lead) << "lead " << lead << (aligned ? ", aligned" : "");
        ++pairs;
      }
      EXPECT_EQ(pairs, aligned ? 19 : 20) << "lead " << lead;
      EXPECT_EQ(pairer.unpaired_drops(), aligned ? 1u : 0u);  // sensor 2's first sample has no partner
    }
  }
  // Two chips on one clock: sensor 2 a few µs early is still sensor 1's partner, not the next one's.
  fw::SamplePairer pairer(kPeriod, true);
  for (hal::TimeNs k = 1; k <= 5; ++k) {
    pairer.push(0, at(k * kPeriod));
    pairer.push(1, at(k * kPeriod - (k % 2 == 0 ? 20'000 : -20'000)));
  }
  fw::SamplePair pair;
  int pairs = 0;
  while (pairer.pop(pair)) ++pairs;
  EXPECT_EQ(pairs, 5);
  EXPECT_EQ(pairer.unpaired_drops(), 0u);
}

TEST(FirmwareSamplePairer, StampsThatNeverMatchAreReportedAsLostPairingAndAPairEndsIt) {
  fw::SamplePairer pairer(kPeriod);
  fw::SamplePair pair;
  int sample = 0;
  // Sensor 2's stamps half a second late: every head is dropped, nothing ever pairs.
  for (; !pairer.pairing_lost() && sample < 1000; ++sample) {
    pairer.push(0, at(sample * kPeriod));
    pairer.push(1, at(sample * kPeriod - 100 * kPeriod));
    while (pairer.pop(pair)) FAIL() << "paired stamps 0.5 s apart";
  }
  EXPECT_TRUE(pairer.pairing_lost());
  EXPECT_LE(sample, static_cast<int>(fw::SamplePairer::kDropsBeforePairingLost));
  pairer.clear(1);
  pairer.clear(0);
  pairer.push(0, at(sample * kPeriod));
  pairer.push(1, at(sample * kPeriod + kPeriod / 10));
  EXPECT_TRUE(pairer.pop(pair));
  EXPECT_FALSE(pairer.pairing_lost());
}

TEST(FirmwareSamplePairer, OccasionalSlipsAreNotLostPairing) {
  fw::SamplePairer pairer(kPeriod);
  fw::SamplePair pair;
  for (int sample = 0; sample < 20'000; ++sample) {
    pairer.push(0, at(sample * kPeriod));
    if (sample % 500 != 0) pairer.push(1, at(sample * kPeriod + 300'000));  // a slip every 2.5 s
    while (pairer.pop(pair)) {
    }
    ASSERT_FALSE(pairer.pairing_lost()) << "sample " << sample;
  }
  EXPECT_GT(pairer.unpaired_drops(), 30u);
}

}  // namespace
}  // namespace driftless::test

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

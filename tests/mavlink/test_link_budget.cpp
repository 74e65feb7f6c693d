// Link budget arithmetic against hand-computed figures.
#include <gtest/gtest.h>

#include <array>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/link_budget.hpp"

namespace driftless::mav {
namespace {

TEST(MavlinkLinkBudget, FrameSizesIncludeTwelveBytesOfFraming) {
  EXPECT_EQ(worst_case_frame_bytes(msg::DriftlessRawSample::info), 94U);  // 82 + 10 header + 2 CRC
  EXPECT_EQ(worst_case_frame_bytes(msg::HighresImu::info), 75U);
  EXPECT_EQ(worst_case_frame_bytes(msg::Heartbeat::info), 21U);
  EXPECT_EQ(worst_case_frame_bytes(msg::DriftlessStatus::info), 155U);  // 143 + 12
}

TEST(MavlinkLinkBudget, RawSamplesAt200HzDoNotFit115200Baud) {
  const std::array<Stream, 1> streams{{{&msg::DriftlessRawSample::info, 200.0}}};
  const LinkBudget budget = evaluate_link(streams, 115200);
  EXPECT_DOUBLE_EQ(budget.load_bytes_per_s, 18800.0);      // 94 B x 200 Hz
  EXPECT_DOUBLE_EQ(budget.capacity_bytes_per_s, 11520.0);  // 10 bits per byte
  EXPECT_FALSE(budget.fits);
  EXPECT_NEAR(budget.rate_scale_to_fit, 11520.0 * 0.9 / 18800.0, 1e-12);
  EXPECT_NEAR(max_rate_hz(streams, 0, 115200), 11520.0 * 0.9 / 94.0, 1e-9);  // 110.3 Hz
}

TEST(MavlinkLinkBudget, FullSetAt200HzFits921600Baud) {
  const std::array<Stream, 5> streams{{{&msg::DriftlessRawSample::info, 200.0},
                                       {&msg::HighresImu::info, 200.0},
                                       {&msg::DriftlessBias::info, 10.0},
                                       {&msg::DriftlessStatus::info, 1.0},
                                       {&msg::Heartbeat::info, 1.0}}};
  // 18800 + 15000 + 1160 + 155 + 21 bytes/s
  const LinkBudget fast = evaluate_link(streams, 921600);
  EXPECT_DOUBLE_EQ(fast.load_bytes_per_s, 35136.0);
  EXPECT_TRUE(fast.fits);
  const LinkBudget slow = evaluate_link(streams, 230400);
  EXPECT_FALSE(slow.fits);
  // With the others kept, HIGHRES_IMU could still have (23040*0.9 - 20136) / 75 Hz.
  EXPECT_NEAR(max_rate_hz(streams, 1, 230400), (23040.0 * 0.9 - 20136.0) / 75.0, 1e-9);
  EXPECT_DOUBLE_EQ(max_rate_hz(streams, 0, 115200), 0.0);  // the others alone exceed 115200
}

}  // namespace
}  // namespace driftless::mav

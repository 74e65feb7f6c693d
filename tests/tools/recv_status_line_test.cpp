// What driftless-recv's live line tells a person watching: besides the link counters, the unit's
// time, the output flags that need attention, the calibration and how sure the filters are.
#include <gtest/gtest.h>

#include "status_line.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

class NoRows final : public run::RowSink {
 public:
  void corrected(const run::CorrectedRow&) override {}
  void bias(const run::BiasRow&) override {}
  void raw(const run::RawRow&) override {}
};

TEST(ToolsRecvStatusLine, ShowsUnitTimeFlagsCalibrationAndSigma) {
  NoRows sink;
  run::StreamRows rows(sink);
  mav::ParserStats stats;
  // Before anything decoded: the counters alone, and no invented values.
  EXPECT_EQ(recv::status_text(0.0, stats, rows).find("flags"), std::string::npos);

  const SyntheticStream s = make_stream(2400, 5);  // 12 s at 200 Hz
  mav::Parser parser;
  for (const auto& frame : s.frames) parser.feed(frame.bytes, [&](const mav::Frame& f) { rows.on_frame(f); });
  const std::string healthy = recv::status_text(200.0, parser.stats(), rows);
  EXPECT_NE(healthy.find("  t 13.0 s"), std::string::npos) << healthy;  // the last sample at 1 s + 5 ms × 2399
  EXPECT_NE(healthy.find("σ ≤ "), std::string::npos) << healthy;
  ASSERT_FALSE(s.status.empty());
  EXPECT_NE(healthy.find(s.status.back().calibration_id == 0 ? "uncalibrated" : "cal "), std::string::npos) << healthy;

  // A degraded, servo-faulted, shocked unit with a calibration: said by name.
  mav::msg::DriftlessStatus status = s.status.back();
  status.output_flags = est::output_flags::degraded | est::output_flags::servo_fault | est::output_flags::sensor1_used |
                        est::output_flags::bias_step;
  status.calibration_id = 0x1a2b3c4d;
  mav::Encoder encoder(1, 1);
  std::array<std::uint8_t, mav::max_frame_length_v2> buffer{};
  const std::size_t n = encoder.encode(status, buffer);
  parser.feed(std::span<const std::uint8_t>(buffer.data(), n), [&](const mav::Frame& f) { rows.on_frame(f); });
  const std::string faulted = recv::status_text(200.0, parser.stats(), rows);
  EXPECT_NE(faulted.find("flags DEGRADED,SERVO-FAULT,BIAS-STEP"), std::string::npos) << faulted;
  EXPECT_NE(faulted.find("cal 1a2b3c4d"), std::string::npos) << faulted;
}

}  // namespace
}  // namespace driftless::tools_test

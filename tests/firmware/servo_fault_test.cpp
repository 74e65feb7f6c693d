// A servo that stalls and then catches up, or that stops short of its command, is found by the
// estimator's servo watch and its sensor left out: the catch-up swing is not output as a body
// rotation, and the misplaced sensor's gravity neither reaches the output nor a bias estimate.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/parser.hpp"
#include "sim_run.hpp"

namespace driftless::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct FaultRun {
  Eigen::Vector3d rotation_error_rad = Eigen::Vector3d::Zero();  // ∫(output − true rate) dt after the fault
  Eigen::Vector3d late_accel_error_mps2 = Eigen::Vector3d::Zero();  // mean over the last 10 s
  int flagged = 0;
  int late_samples_without_faulty_sensor = 0;  // in the last 10 s, of those not flagged degraded
  int late_samples = 0;
  std::array<Eigen::Vector3d, 2> accel_bias_mps2{};  // both sensors' estimates at the end
  std::uint32_t uncommanded = 0;
  std::uint32_t misplaced = 0;
};

FaultRun run_with(const sim::Fault& fault, double seconds, bool inject = true) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::datasheet);
  if (inject) unit.faults = {fault};
  SimRun run(unit, fw::UnitConfig{}, 3);
  run.keep_samples = true;
  EXPECT_TRUE(run.start()) << run.last_error;
  run.run_for(seconds);
  // The lab unit rests: its true rate and specific force are constant.
  const sim::TruthSample truth = run.unit.truth()[run.unit.truth().size() - 1];
  const double boot_s = hal::to_seconds(run.loop->boot_time());
  const double fault_s = hal::to_seconds(fault.at) - boot_s;
  const double end_s = run.outputs.back().t_s;
  const std::uint16_t faulty_used = fault.target == 0 ? est::output_flags::sensor1_used : est::output_flags::sensor2_used;
  FaultRun r;
  for (std::size_t k = 1; k < run.outputs.size(); ++k) {
    const auto& out = run.outputs[k];
    if ((out.flags & est::output_flags::servo_fault) != 0) ++r.flagged;
    if (out.t_s > fault_s) r.rotation_error_rad += (out.gyro_radps - truth.omega_b_radps) * (out.t_s - run.outputs[k - 1].t_s);
    // What a user who trusts every sample not flagged degraded gets.
    if (out.t_s > end_s - 10.0 && (out.flags & est::output_flags::degraded) == 0) {
      ++r.late_samples;
      r.late_accel_error_mps2 += out.accel_mps2 - truth.specific_force_b_mps2;
      if ((out.flags & faulty_used) == 0) ++r.late_samples_without_faulty_sensor;
    }
  }
  r.late_accel_error_mps2 /= r.late_samples;
  for (int i = 0; i < 2; ++i) r.accel_bias_mps2[static_cast<std::size_t>(i)] = run.loop->estimator().accel_filter().bias(i);
  r.uncommanded = run.loop->estimator().servo_watch().uncommanded_motions(fault.target);
  r.misplaced = run.loop->estimator().servo_watch().misplacements(fault.target);
  return r;
}

// Both servos stall for 12 s (through two of their commands) and then catch up with a swing of
// 180° that the schedule does not know of. Unwatched, half of it was output as body rotation.
TEST(FirmwareServoFault, AStallAndItsCatchUpAreFlaggedAndNotOutputAsRotation) {
  for (int servo = 0; servo < 2; ++servo) {
    sim::Fault stall;
    stall.kind = sim::FaultKind::servo_stall;
    stall.target = servo;
    stall.at = 12 * hal::kNsPerSecond;
    stall.duration = 12 * hal::kNsPerSecond;
    const FaultRun r = run_with(stall, 45.0);
    const FaultRun clean = run_with(stall, 45.0, false);
    EXPECT_EQ(clean.flagged, 0) << "servo " << servo + 1;
    EXPECT_GE(r.uncommanded + r.misplaced, 1u) << "servo " << servo + 1;
    EXPECT_GT(r.flagged, 0) << "servo " << servo + 1;
    EXPECT_LT((r.rotation_error_rad - clean.rotation_error_rad).norm(), 3.0 * kDeg)
        << "servo " << servo + 1 << ": " << r.rotation_error_rad.transpose() / kDeg << " against "
        << clean.rotation_error_rad.transpose() / kDeg << " (deg)";
    // It caught up: back in the output at the end.
    EXPECT_LT(r.late_samples_without_faulty_sensor, r.late_samples / 2) << "servo " << servo + 1;
  }
}

// Servo 2 turns about the level unit's x axis, so a landing 10° short tilts its sensor's gravity
// by 1.7 m/s²; unwatched, half of that went into the output (its mean over the last 10 s was off by
// 0.195 m/s² against the same run without the fault). Servo 1 turns about the vertical, where
// gravity cannot show its landing (nor does its error reach the accelerometer output).
TEST(FirmwareServoFault, AServoThatStopsShortIsFoundAndHeldOutOfTheOutput) {
  sim::Fault short_stop;
  short_stop.kind = sim::FaultKind::servo_stop_short;
  short_stop.target = 1;
  short_stop.at = 12 * hal::kNsPerSecond;
  short_stop.magnitude = 10.0 * kDeg;
  const FaultRun r = run_with(short_stop, 45.0);
  // Uncalibrated, the output's error is mostly scale factor: the same unit without the fault is
  // the reference.
  const FaultRun clean = run_with(short_stop, 45.0, false);
  EXPECT_EQ(clean.flagged, 0);
  EXPECT_GE(r.misplaced, 2u);
  EXPECT_GT(r.flagged, 0);
  EXPECT_LT((r.late_accel_error_mps2 - clean.late_accel_error_mps2).norm(), 0.05)  // 5 mg
      << r.late_accel_error_mps2.transpose() << " against " << clean.late_accel_error_mps2.transpose();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT((r.accel_bias_mps2[i] - clean.accel_bias_mps2[i]).norm(), 0.05)
        << "sensor " << i + 1 << ": " << r.accel_bias_mps2[i].transpose() << " against " << clean.accel_bias_mps2[i].transpose();
  }
  // Held out of every sample not flagged degraded.
  EXPECT_EQ(r.late_samples_without_faulty_sensor, r.late_samples);
}

// What a ground station sees of it: HEARTBEAT goes CRITICAL while a sensor is held out, and
// DRIFTLESS_STATUS counts the misplacements and says which servo is out.
class HealthLink final : public hal::ByteStream {
 public:
  hal::StreamResult write(std::span<const std::uint8_t> bytes) override {
    parser_.feed(bytes, [&](const mav::Frame& f) {
      if (auto h = mav::decode<mav::msg::Heartbeat>(f)) heartbeat_states.push_back(h->system_status);
      if (auto st = mav::decode<mav::msg::DriftlessStatus>(f)) statuses.push_back(*st);
    });
    return {hal::StreamResult::Status::ok, bytes.size()};
  }
  hal::StreamResult read(std::span<std::uint8_t>) override { return {hal::StreamResult::Status::would_block, 0}; }
  std::vector<std::uint8_t> heartbeat_states;
  std::vector<mav::msg::DriftlessStatus> statuses;

 private:
  mav::Parser parser_;
};

TEST(FirmwareServoFault, AHeldOutServoMakesTheHeartbeatCriticalAndIsCountedInTheStatus) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::datasheet);
  sim::Fault short_stop;
  short_stop.kind = sim::FaultKind::servo_stop_short;
  short_stop.target = 1;
  short_stop.at = 12 * hal::kNsPerSecond;
  short_stop.magnitude = 10.0 * kDeg;
  unit.faults = {short_stop};
  HealthLink link;
  SimRun run(unit, fw::UnitConfig{}, 3, &link);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(10.0);
  ASSERT_FALSE(link.statuses.empty());
  EXPECT_EQ(link.statuses.back().servos_held_out, 0);
  EXPECT_EQ(link.heartbeat_states.back(), static_cast<std::uint8_t>(mav::MavState::active));
  run.run_for(35.0);
  const mav::msg::DriftlessStatus& last = link.statuses.back();
  EXPECT_EQ(last.servos_held_out, 0b10);
  EXPECT_GE(last.servo_misplacements[1], 2u);
  EXPECT_EQ(last.servo_misplacements[0], 0u);
  EXPECT_EQ(last.servo_misplacements[1], run.loop->estimator().servo_watch().misplacements(1));
  EXPECT_EQ(link.heartbeat_states.back(), static_cast<std::uint8_t>(mav::MavState::critical));
}

}  // namespace
}  // namespace driftless::test

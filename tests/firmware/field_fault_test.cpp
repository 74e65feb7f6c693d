// The firmware against the field faults of the simulated unit: each is found (counted in what
// DRIFTLESS_STATUS carries, or flagged), the unit recovers by itself, and the stream goes on.
#include <gtest/gtest.h>

#include <cmath>

#include "driftless/sim_hal/scenarios.hpp"
#include "sim_run.hpp"

namespace driftless::test {
namespace {

constexpr double kFaultAtS = 20.0;

struct Outcome {
  fw::LoopCounters loop;
  std::array<drv::Mpu6050Counters, 2> imu;
  fw::UnitHealth end_health;
  bool critical_during = false;   // HEARTBEAT critical at some sample after the fault
  double longest_gap_s = 0.0;     // between output samples, from the fault on
  double shortest_gap_s = 1e9;    // likewise: negative when the stream's time ran back
  std::size_t samples_after = 0;
  bool delivering_at_end = false;
};

Outcome run_with(const std::vector<sim::Fault>& faults, double seconds = 40.0) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::datasheet);
  unit.faults = faults;
  SimRun run(unit, fw::UnitConfig{}, 11);
  run.keep_samples = true;
  EXPECT_TRUE(run.start()) << run.last_error;
  Outcome o;
  const double boot_s = hal::to_seconds(run.loop->boot_time());
  // Step in 10 ms slices so HEARTBEAT's state is seen while no sample comes.
  while (hal::to_seconds(run.unit.clock().now()) < seconds) {
    run.run_for(0.01);
    if (hal::to_seconds(run.unit.clock().now()) > kFaultAtS && run.loop->health().critical) o.critical_during = true;
  }
  double last = -1.0;
  for (const fw::StreamSample& s : run.samples) {
    const double t = static_cast<double>(s.time_usec) / 1e6 + boot_s;
    if (t < kFaultAtS) {
      last = t;
      continue;
    }
    ++o.samples_after;
    o.longest_gap_s = std::max(o.longest_gap_s, t - last);
    o.shortest_gap_s = std::min(o.shortest_gap_s, t - last);
    last = t;
  }
  o.loop = run.loop->counters();
  for (int i = 0; i < 2; ++i) o.imu[static_cast<std::size_t>(i)] = run.loop->imu(i).counters();
  o.end_health = run.loop->health();
  o.delivering_at_end = !o.end_health.critical;
  return o;
}

sim::Fault typical(sim::FaultKind kind, int target = 0) { return sim::typical_fault(kind, hal::from_seconds(kFaultAtS), target); }

TEST(FirmwareFieldFaults, ACleanRunCountsNoFieldFault) {
  const Outcome o = run_with({});
  EXPECT_EQ(o.loop.data_ready_spurious, 0U);
  EXPECT_EQ(o.loop.data_ready_timeouts, 0U);
  EXPECT_EQ(o.loop.servo_errors, 0U);
  EXPECT_EQ(o.loop.pwm_restarts, 0U);
  EXPECT_EQ(o.end_health.pwm_i2c_errors, 0U);
  EXPECT_EQ(o.imu[0].whoami_mismatches + o.imu[1].whoami_mismatches, 0U);
  EXPECT_FALSE(o.critical_during);
  EXPECT_LT(o.longest_gap_s, 0.011);
}

TEST(FirmwareFieldFaults, AnotherChipAtTheSensorsAddressIsFoundByTheRegisterCheckAndOutwaited) {
  const Outcome o = run_with({typical(sim::FaultKind::wrong_whoami, 1)});
  EXPECT_GE(o.imu[1].whoami_mismatches, 1U);
  EXPECT_EQ(o.imu[0].whoami_mismatches, 0U);
  EXPECT_GE(o.loop.sensor_restarts, 1U);
  EXPECT_TRUE(o.critical_during);
  EXPECT_TRUE(o.delivering_at_end);
  EXPECT_LT(o.longest_gap_s, 0.1);  // sensor 1 carried on alone
}

TEST(FirmwareFieldFaults, ACorruptedRangeRegisterIsFoundAndTheSensorSetUpAgain) {
  const Outcome o = run_with({typical(sim::FaultKind::register_corrupt, 0)});
  EXPECT_GE(o.imu[0].config_mismatches, 1U);
  EXPECT_GE(o.loop.sensor_restarts, 1U);
  EXPECT_TRUE(o.delivering_at_end);
}

TEST(FirmwareFieldFaults, APca9685ThatLostPowerIsSetUpAgainAndTheServosMoveOn) {
  const Outcome o = run_with({typical(sim::FaultKind::pwm_gone)});
  EXPECT_EQ(o.loop.pwm_restarts, 1U);
  EXPECT_GT(o.end_health.pwm_i2c_errors, 0U);
  EXPECT_TRUE(o.delivering_at_end);
  EXPECT_LT(o.longest_gap_s, 0.011);
}

TEST(FirmwareFieldFaults, ADeadDataReadyLineIsCountedAndTheUnitReadsOnItsOwnClock) {
  const Outcome clean = run_with({});
  const Outcome o = run_with({typical(sim::FaultKind::drdy_missing)});
  EXPECT_GE(o.loop.data_ready_timeouts, 50U);  // 1 s at one timeout per three periods: ~66
  // No sample lost: the FIFO kept them. Without edges sensor 1's samples are timed from the reads,
  // up to a period off, so a clock slip during the fault may fall one sample from where it fell.
  EXPECT_NEAR(static_cast<double>(o.loop.pairs), static_cast<double>(clean.loop.pairs), 1.0);
  EXPECT_LT(o.longest_gap_s, 0.05);
}

// Sensor 2's line only times its samples; the loop waits on sensor 1's. Its silence is counted all
// the same, or a dead line would show nowhere in the stream.
TEST(FirmwareFieldFaults, ADeadDataReadyLineOnSensorTwoIsCountedAndNoSampleIsLost) {
  const Outcome clean = run_with({});
  const Outcome o = run_with({typical(sim::FaultKind::drdy_missing, 1)});
  EXPECT_GE(o.loop.data_ready_timeouts, 50U);  // 1 s at one per three periods: ~66
  EXPECT_LE(o.loop.data_ready_timeouts, 70U);
  EXPECT_GT(o.loop.samples_timed_by_read[1], clean.loop.samples_timed_by_read[1] + 150);
  EXPECT_NEAR(static_cast<double>(o.loop.pairs), static_cast<double>(clean.loop.pairs), 1.0);
  EXPECT_LT(o.longest_gap_s, 0.011);
}

TEST(FirmwareFieldFaults, SpuriousDataReadyEdgesAreCountedAndNoSampleIsLost) {
  const Outcome clean = run_with({});
  const Outcome o = run_with({typical(sim::FaultKind::drdy_spurious)});
  EXPECT_GT(o.loop.data_ready_spurious, 250U);  // ~500 injected; those within a quarter period of the grid pass
  // As with a dead line: a stray edge can leave a few samples timed from the read.
  EXPECT_NEAR(static_cast<double>(o.loop.pairs), static_cast<double>(clean.loop.pairs), 1.0);
}

// Sensor 2's line times its samples (issue 13): stray edges on it are refused, counted as sensor
// 1's are, and take no sample's instant.
TEST(FirmwareFieldFaults, SpuriousEdgesOnSensorTwosLineAreCountedAndNoSampleIsLost) {
  const Outcome clean = run_with({});
  const Outcome o = run_with({typical(sim::FaultKind::drdy_spurious, 1)});
  EXPECT_GT(o.loop.data_ready_spurious, 250U);
  EXPECT_EQ(clean.loop.data_ready_spurious, 0U);
  EXPECT_NEAR(static_cast<double>(o.loop.pairs), static_cast<double>(clean.loop.pairs), 1.0);
  EXPECT_LT(o.longest_gap_s, 0.011);
}

TEST(FirmwareFieldFaults, ABusHeldLowIsCountedOnBothSensorsAndBothComeBack) {
  const Outcome o = run_with({typical(sim::FaultKind::bus_low)});
  EXPECT_GT(o.imu[0].bus_errors, 0U);
  EXPECT_GT(o.imu[1].bus_errors, 0U);
  EXPECT_TRUE(o.critical_during);
  EXPECT_TRUE(o.delivering_at_end);
}

TEST(FirmwareFieldFaults, BothSensorsFrozenStopTheSamplesFlaggedCriticalAndTheStreamComesBack) {
  sim::Fault f = typical(sim::FaultKind::stuck_data, sim::kBothTargets);
  f.duration = hal::from_seconds(1.0);
  const Outcome o = run_with({f});
  EXPECT_GE(o.imu[0].stuck_data, 1U);
  EXPECT_GE(o.imu[1].stuck_data, 1U);
  EXPECT_TRUE(o.critical_during);
  EXPECT_TRUE(o.delivering_at_end);
  EXPECT_GT(o.longest_gap_s, 0.5);   // nothing to output while both are frozen...
  EXPECT_LT(o.longest_gap_s, 5.0);   // ...and back well within one dwell
  EXPECT_GT(o.samples_after, 3000U);
}

// The board's clock steps a second ahead or back while the chips sample on: the stream's time
// runs on evenly through it (it used to run back a second, or to space samples 0.2 % too long
// for minutes), and the step is counted.
TEST(FirmwareFieldFaults, AClockStepIsCountedAndTheStreamsTimeRunsOnEvenly) {
  for (const double step_s : {1.0, -1.0}) {
    sim::Fault f = typical(sim::FaultKind::clock_jump);
    f.step_s = step_s;
    const Outcome o = run_with({f});
    EXPECT_EQ(o.loop.clock_steps, 1U) << step_s;
    EXPECT_GT(o.shortest_gap_s, 0.0) << step_s;
    EXPECT_LT(o.longest_gap_s, 0.011) << step_s;
    EXPECT_TRUE(o.delivering_at_end) << step_s;
  }
  EXPECT_EQ(run_with({}).loop.clock_steps, 0U);
}

}  // namespace
}  // namespace driftless::test

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "driftless/estimator/schedule.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/mavlink/status_text.hpp"
#include "sim_run.hpp"

namespace driftless::test {
namespace {

// Two free-running chips slip one sample against each other every 1/(rate·Δf) seconds; the
// loop must lose exactly those samples and no others, however the sampling phases fall.
TEST(FirmwareSuperloop, DropsExactlyTheSamplesTheChipClocksSlip) {
  for (double error : {0.0, 1e-4, 5e-4, 1e-3}) {
    auto unit = SimRun::scenario("lab", sim::UnitPreset::ideal);
    unit.clock_frequency_error = std::array<double, 2>{0.0, error};
    SimRun run(unit, fw::UnitConfig{}, 5);
    ASSERT_TRUE(run.start()) << run.last_error;
    run.run_for(1.0);  // the start-up stagger between the two bring-ups is not a slip
    const auto before = run.loop->pairer().unpaired_drops();
    run.run_for(100.0);
    const double slips = error * 200.0 * 100.0;
    EXPECT_NEAR(static_cast<double>(run.loop->pairer().unpaired_drops() - before), slips, 1.0) << "clock error " << error;
    EXPECT_EQ(run.loop->pairer().overflow_drops(), 0u);
  }
}

// Issue 15: in burst mode a chip loses a sample whenever its data-ready comes twice between two
// reads. The lab unit of seed 1 (sensor 2 0.13 % faster than sensor 1) lost ~7 every 3.8 s; the
// sample clock drifted ~8 ms/s from its true instants and at 76 s sensor 1's queue overflowed
// and no pair was ever formed again. Over the whole run every sample must pair but those lost.
TEST(FirmwareSuperloop, BurstModeKeepsPairingOverMinutes) {
  fw::UnitConfig config;
  config.imu.read_mode = fw::ImuReadMode::burst;
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::datasheet), config, 1);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(120.0);
  const auto pairs = static_cast<double>(run.loop->counters().pairs);
  EXPECT_EQ(run.loop->pairer().overflow_drops(), 0u);
  EXPECT_GT(pairs, 0.98 * 120.0 * 200.0);
  EXPECT_LT(static_cast<double>(run.loop->pairer().unpaired_drops()), 0.02 * pairs);
  const auto before = run.loop->counters().pairs;
  run.run_for(1.0);
  EXPECT_GT(static_cast<double>(run.loop->counters().pairs - before), 0.95 * 200.0) << "pairs still flow at the end";
  // Two minutes of live noise: no freeze is reported and no sample is withheld as a repeat.
  EXPECT_EQ(run.loop->imu(0).counters().stuck_data + run.loop->imu(1).counters().stuck_data, 0u);
  EXPECT_EQ(run.loop->counters().repeated_samples_withheld, 0u);
  EXPECT_EQ(run.loop->counters().pairing_losses, 0u);
}

// Issue 15: 0.1 s of frozen data went out as ~20 fresh samples. Now the frozen sensor is found
// within a few samples, none of its repeats reaches the estimator, the other sensor carries the
// output alone (flagged), and the pairs come back when the data moves.
TEST(FirmwareSuperloop, AShortFreezeOfEitherSensorIsFlaggedAndNeverFedAsFresh) {
  constexpr std::uint16_t kFresh[2] = {0x03, 0x18};  // gyro and accel fresh bits of sensor 1, 2
  for (const fw::ImuReadMode mode : {fw::ImuReadMode::fifo, fw::ImuReadMode::burst}) {
    for (int frozen = 0; frozen < 2; ++frozen) {
      const auto name = ::testing::Message() << (mode == fw::ImuReadMode::fifo ? "fifo" : "burst") << ", sensor " << frozen + 1;
      auto unit = SimRun::scenario("lab", sim::UnitPreset::datasheet);
      sim::Fault freeze;
      freeze.at = 3 * hal::kNsPerSecond;
      freeze.kind = sim::FaultKind::stuck_data;
      freeze.target = frozen;
      freeze.duration = 100'000'000;
      unit.faults = {freeze};
      fw::UnitConfig config;
      config.imu.read_mode = mode;
      SimRun run(unit, config, 7);
      run.keep_samples = true;
      ASSERT_TRUE(run.start()) << run.last_error;
      run.run_for(5.0);
      const double boot_s = hal::to_seconds(run.loop->boot_time());
      const double freeze_s = hal::to_seconds(freeze.at) - boot_s;
      const double period_s = 1.0 / 200.0;
      const std::size_t f = static_cast<std::size_t>(frozen);
      int fresh_while_frozen = 0, flagged = 0, in_window = 0;
      for (std::size_t k = 1; k < run.samples.size(); ++k) {
        const fw::StreamSample& s = run.samples[k];
        const bool fresh = (s.sample_flags & kFresh[f]) != 0;
        const double t = s.input.t_s;
        if (t > freeze_s + 1.5 * period_s && t < freeze_s + 0.1) {
          ++in_window;
          fresh_while_frozen += fresh ? 1 : 0;
          if (!fresh && (run.outputs[k].flags & est::output_flags::degraded) != 0) ++flagged;
        }
        // No sample of the frozen sensor enters the estimator as fresh twice with the same value.
        const fw::StreamSample& p = run.samples[k - 1];
        if (fresh && (p.sample_flags & kFresh[f]) != 0) {
          ASSERT_FALSE(s.input.gyro_radps[f] == p.input.gyro_radps[f] && s.input.accel_mps2[f] == p.input.accel_mps2[f])
              << name << " t=" << t;
        }
      }
      const auto& c = run.loop->imu(frozen).counters();
      EXPECT_EQ(c.stuck_data, 1u) << name;
      EXPECT_EQ(c.resets, 1u) << name << ": a 0.1 s freeze is waited out, not a re-initialisation";
      EXPECT_LE(fresh_while_frozen, static_cast<int>(run.loop->imu(frozen).config().stuck_sample_limit)) << name;
      EXPECT_GT(in_window, 15) << name << ": the other sensor kept the output going";
      EXPECT_GE(flagged, in_window - static_cast<int>(run.loop->imu(frozen).config().stuck_sample_limit)) << name;
      EXPECT_FALSE(run.loop->imu(frozen).data_frozen()) << name;
      // Recovered: the last second is dual samples again.
      int dual = 0, last_second = 0;
      for (const fw::StreamSample& s : run.samples) {
        if (s.input.t_s < run.samples.back().input.t_s - 1.0) continue;
        ++last_second;
        dual += (s.sample_flags & (kFresh[0] | kFresh[1])) == (kFresh[0] | kFresh[1]) ? 1 : 0;
      }
      EXPECT_GT(dual, 0.97 * last_second) << name;
    }
  }
}

// Issue 13: sensor 2 is read just after sensor 1's data-ready edge, so the read bounded its
// instant up to a whole period late and the two halves of a pair were up to 2.5 ms apart in truth
// while the stream said they were one instant. Each sensor's samples are now timed by its own
// edge, and sensor 2's instant goes out as its offset from sensor 1's.
TEST(FirmwareSuperloop, EachSensorIsTimedByItsOwnDataReadyEdge) {
  for (const fw::ImuReadMode mode : {fw::ImuReadMode::fifo, fw::ImuReadMode::burst}) {
    const auto name = ::testing::Message() << (mode == fw::ImuReadMode::fifo ? "fifo" : "burst");
    fw::UnitConfig config;
    config.imu.read_mode = mode;
    SimRun run(SimRun::scenario("flight", sim::UnitPreset::datasheet), config, 3);
    std::vector<hal::TimeNs> taken[2];
    run.board.add_truth_sink([&](const sim::TruthSample& t) { taken[0].push_back(std::llround(t.t_s * 1e9)); });
    run.unit.imu(1).set_sample_listener([&](hal::TimeNs t) { taken[1].push_back(t); });
    run.keep_samples = true;
    ASSERT_TRUE(run.start()) << run.last_error;
    run.run_for(30.0);
    const hal::TimeNs boot = run.loop->boot_time();
    // How far an instant lies from the nearest sample the chip really took.
    auto error_ns = [&](int sensor, hal::TimeNs t) {
      const std::vector<hal::TimeNs>& v = taken[sensor];
      const auto it = std::lower_bound(v.begin(), v.end(), t);
      hal::TimeNs best = std::numeric_limits<hal::TimeNs>::max();
      if (it != v.end()) best = *it - t;
      if (it != v.begin()) best = std::min(best, t - *std::prev(it));
      return best;
    };
    std::size_t pairs = 0;
    std::size_t to_the_microsecond = 0;
    hal::TimeNs worst = 0;
    double earliest_offset_s = 1.0;
    double latest_offset_s = -1.0;
    for (const fw::StreamSample& s : run.samples) {
      constexpr std::uint16_t kBothFresh = 0x03 | 0x18;  // gyro and accel of sensor 1 and of sensor 2
      // Until the first edges are in, the read is all there is (the start-up's first samples).
      if ((s.sample_flags & kBothFresh) != kBothFresh || s.input.t_s < 0.5) continue;
      // The stream's instants are whole µs: truncated, so up to 1 µs early; the offset is rounded to whole µs as well.
      const hal::TimeNs t1 = boot + static_cast<hal::TimeNs>(s.time_usec) * 1000;
      const hal::TimeNs t2 = t1 + std::llround(s.input.sensor2_offset_s * 1e9);
      const hal::TimeNs e = std::max(error_ns(0, t1), error_ns(1, t2));
      ++pairs;
      if (e <= 2'000) ++to_the_microsecond;
      worst = std::max(worst, e);
      earliest_offset_s = std::min(earliest_offset_s, s.input.sensor2_offset_s);
      latest_offset_s = std::max(latest_offset_s, s.input.sensor2_offset_s);
    }
    ASSERT_GT(pairs, 5000u) << name;
    // The few reads whose count an edge crossed are timed on from the last edge: tens of µs.
    EXPECT_GT(static_cast<double>(to_the_microsecond), 0.95 * static_cast<double>(pairs)) << name;
    EXPECT_LT(worst, 50'000) << name << ": a sample timed a period off";
    EXPECT_GT(latest_offset_s - earliest_offset_s, 1e-3) << name << ": the two chips' phases drift, and the offset says so";
    // Sensor 2's half is the sample it took next after sensor 1's (a tenth of a period's grace).
    EXPECT_GE(earliest_offset_s, -0.5e-3) << name;
    EXPECT_LT(latest_offset_s, 4.5e-3) << name;
    EXPECT_LT(static_cast<double>(run.loop->counters().samples_timed_by_read[1]), 0.05 * static_cast<double>(pairs)) << name;
  }
}

TEST(FirmwareSuperloop, RunsTheScheduleOnTheServosAndFeedsTheEstimator) {
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 2);
  run.keep_samples = true;
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(42.0);
  ASSERT_GT(run.samples.size(), 8000u);
  // The commanded angles follow the schedule, and the true servo angles follow the commands.
  const auto& schedule = run.config.estimator.schedule;
  int checked = 0;
  for (std::size_t k = 0; k < run.samples.size(); k += 50) {
    const auto& s = run.samples[k];
    const est::ScheduleState expected = est::schedule_at(schedule, s.input.t_s - run.samples.front().input.t_s);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_NEAR(s.input.command_rad[i], expected.command_rad[i], 0.01) << "t=" << s.input.t_s;
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
  const sim::TruthSample truth = run.unit.world().truth();
  const double last_cmd = run.samples.back().input.command_rad[0];
  EXPECT_NEAR(truth.theta_rad[0], last_cmd, 0.01);  // ideal servo: lands on its command
  EXPECT_GT(run.loop->estimator().gyro_filter().accepted_updates(), 5000u);
}

TEST(FirmwareSuperloop, SensorFaultsAreCountedAndTheLoopRecovers) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::ideal);
  sim::Fault nack;
  nack.at = 5 * hal::kNsPerSecond;
  nack.kind = sim::FaultKind::i2c_nack;
  nack.target = 1;
  nack.count = 5;
  sim::Fault reset;
  reset.at = 10 * hal::kNsPerSecond;
  reset.kind = sim::FaultKind::sensor_reset;
  reset.target = 0;
  sim::Fault overflow;
  overflow.at = 15 * hal::kNsPerSecond;
  overflow.kind = sim::FaultKind::fifo_overflow;
  overflow.target = 1;
  unit.faults = {nack, reset, overflow};
  SimRun run(unit, fw::UnitConfig{}, 3);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(25.0);
  const auto& c1 = run.loop->imu(0).counters();
  const auto& c2 = run.loop->imu(1).counters();
  EXPECT_GE(c2.bus_nacks, 5u);
  EXPECT_GE(c1.config_mismatches, 1u);  // the brown-out is seen on read-back
  EXPECT_GE(c1.resets, 2u);             // and the driver re-initialised the chip
  EXPECT_GE(c2.fifo_overflows, 1u);
  EXPECT_GE(run.loop->counters().sensor_restarts, 1u);
  // And the unit kept going: both sensors running, samples still flowing at the end.
  EXPECT_EQ(run.loop->imu(0).state(), drv::Mpu6050State::running);
  EXPECT_EQ(run.loop->imu(1).state(), drv::Mpu6050State::running);
  const auto pairs = run.loop->counters().pairs;
  run.run_for(2.0);
  EXPECT_NEAR(static_cast<double>(run.loop->counters().pairs - pairs), 400.0, 5.0);
}

TEST(FirmwareSuperloop, ASensorThatStopsAnsweringLeavesAFlaggedSingleSensorOutput) {
  auto unit = SimRun::scenario("lab", sim::UnitPreset::ideal);
  sim::Fault nack;
  nack.at = 20 * hal::kNsPerSecond;
  nack.kind = sim::FaultKind::i2c_nack;
  nack.target = 1;
  nack.count = 60;  // outlasts the driver's retries: sensor 2 is away for several seconds
  unit.faults = {nack};
  SimRun run(unit, fw::UnitConfig{}, 4);
  run.keep_samples = true;
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(30.0);
  std::size_t single = 0;
  for (std::size_t k = 0; k < run.outputs.size(); ++k) {
    const auto& out = run.outputs[k];
    const bool sensor2_fresh = (run.samples[k].sample_flags & 0x38u) != 0;  // gyro2, accel2, temp2 fresh
    if (!sensor2_fresh) {
      ++single;
      EXPECT_TRUE(out.flags & est::output_flags::degraded);
      EXPECT_TRUE(out.flags & est::output_flags::sensor1_used);
      EXPECT_FALSE(out.flags & est::output_flags::sensor2_used);
      EXPECT_FALSE(out.flags & est::output_flags::filter_updated);
    }
  }
  // Sensor 2 was gone for seconds, yet the output kept coming at the full rate from sensor 1.
  EXPECT_GT(single, 400u);
  EXPECT_NEAR(static_cast<double>(run.outputs.size()), 30.0 * 200.0, 0.01 * 30.0 * 200.0);
}

// A unit that reads its FIFO without the temperature gives the estimator no temperature (NaN,
// which the filters skip), not 0 °C, and the stream says the temperature is not fresh.
TEST(FirmwareSuperloop, AMissingTemperatureIsNoTemperatureNotZeroDegrees) {
  fw::UnitConfig config;
  config.imu.fifo_temperature = false;
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), config, 4);
  run.keep_samples = true;
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(2.0);
  ASSERT_GT(run.samples.size(), 300u);
  constexpr std::uint16_t kTempFresh = static_cast<std::uint16_t>(mav::DriftlessSampleFlags::temp1_fresh) |
                                       static_cast<std::uint16_t>(mav::DriftlessSampleFlags::temp2_fresh);
  for (const fw::StreamSample& s : run.samples) {
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_TRUE(std::isnan(s.input.temp_c[i])) << "sensor " << i + 1 << " at t=" << s.input.t_s << ": " << s.input.temp_c[i];
      ASSERT_TRUE(std::isnan(s.temp_c[i])) << "sensor " << i + 1 << " at t=" << s.input.t_s;
    }
    ASSERT_EQ(s.sample_flags & kTempFresh, 0) << "t=" << s.input.t_s;
  }
  EXPECT_EQ(run.loop->estimator().gyro_filter().temperature_offset(0), 0.0);
}

// A servo command the PWM chip did not take is sent again on the next sample, not a dwell later.
TEST(FirmwareSuperloop, AFailedServoCommandIsRetriedOnTheNextSample) {
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 3);
  run.keep_samples = true;
  ASSERT_TRUE(run.start()) << run.last_error;
  const double dwell_s = run.config.estimator.schedule.dwell_s;
  run.run_for(dwell_s - 0.2);  // just before the first move (servo 1)
  run.unit.bus().inject_nack(run.config.servo.pca9685_address, 3);
  run.run_for(1.0);
  ASSERT_FALSE(run.samples.empty());
  const double t0 = run.samples.front().input.t_s;
  std::size_t move = 0;
  while (move < run.samples.size() && run.samples[move].input.t_s - t0 < dwell_s) ++move;
  ASSERT_GT(move, 0u);
  ASSERT_LT(move + 20, run.samples.size());
  // Each failed command also makes the loop check the PCA9685 (watch_pwm_chip), which takes one of
  // the three NACKs: two commands refused, three I2C errors in all.
  EXPECT_EQ(run.loop->counters().servo_errors, 2u);
  EXPECT_EQ(run.loop->health().pwm_i2c_errors, 3u);
  const double before = run.samples[move - 1].input.command_rad[0];
  EXPECT_EQ(run.samples[move].input.command_rad[0], before) << "the first attempt was refused";
  EXPECT_NE(run.samples[move + 5].input.command_rad[0], before) << "not retried within 5 samples";
  EXPECT_NEAR(run.samples[move + 5].input.command_rad[0], -before, 0.01);
}

TEST(FirmwareSuperloop, MissingSensorIsAClearStartError) {
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 1, nullptr,
             [](sim::SimUnitConfig& unit) { unit.imu_address = {0x68, 0x6A}; });  // nothing answers at 0x69
  EXPECT_FALSE(run.start());
  EXPECT_NE(run.last_error.find("sensor 2"), std::string::npos) << run.last_error;
  EXPECT_NE(run.last_error.find("0x69"), std::string::npos) << run.last_error;
  EXPECT_NE(run.last_error.find("wiring"), std::string::npos) << run.last_error;
  EXPECT_EQ(run.last_error.rfind("sensor 2 (MPU6050 at I2C address 0x69) did not start: ", 0), 0u) << run.last_error;
  EXPECT_NE(run.last_error.find("expected 0x68). Check its wiring and power, that AD0 is high for this address, and "
                                "imu.address2 in the configuration."),
            std::string::npos)
      << run.last_error;
}

// A unit that cannot start is not silent: a board retries and says why on its link every time.
TEST(FirmwareSuperloop, AUnitThatCannotStartSaysWhyOnItsLink) {
  class Laptop final : public hal::ByteStream {
   public:
    hal::StreamResult write(std::span<const std::uint8_t> bytes) override {
      parser.feed(bytes, [&](const mav::Frame& f) {
        if (const auto h = mav::decode<mav::msg::Heartbeat>(f)) heartbeats.push_back(*h);
        if (mav::decode<mav::msg::DriftlessStatus>(f)) ++statuses;
        if (const auto t = mav::decode<mav::msg::Statustext>(f)) {
          texts.add(*t, [&](const mav::StatusText& text) { said.emplace_back(text.text); });
        }
      });
      return {hal::StreamResult::Status::ok, bytes.size()};
    }
    hal::StreamResult read(std::span<std::uint8_t>) override { return {hal::StreamResult::Status::would_block, 0}; }
    mav::Parser parser;
    mav::StatusTextAssembler texts;
    std::vector<mav::msg::Heartbeat> heartbeats;
    int statuses = 0;
    std::vector<std::string> said;
  } laptop;
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 1, &laptop,
             [](sim::SimUnitConfig& unit) { unit.imu_address = {0x68, 0x6A}; });  // nothing answers at 0x69
  for (int attempt = 0; attempt < 3; ++attempt) {
    ASSERT_FALSE(run.start());
    run.loop->report_not_started(run.last_error);
    run.unit.clock().sleep_until(run.unit.clock().now() + hal::kNsPerSecond);
  }
  ASSERT_EQ(laptop.said.size(), 3u);
  for (const std::string& text : laptop.said) EXPECT_EQ(text, run.last_error);
  EXPECT_GT(run.last_error.size(), mav::kStatusTextChunkLength) << "the test should cover chunking";
  ASSERT_FALSE(laptop.heartbeats.empty());
  EXPECT_EQ(laptop.heartbeats.back().system_status, static_cast<std::uint8_t>(mav::MavState::critical));
  EXPECT_GT(laptop.statuses, 0);
  EXPECT_EQ(run.loop->tx().queued_bytes(), 0u) << "handed to the link, not left queued";
}

TEST(FirmwareSuperloop, MissingPwmChipIsAClearStartError) {
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 1, nullptr,
             [](sim::SimUnitConfig& unit) { unit.pwm_address = 0x41; });  // nothing answers at 0x40
  EXPECT_FALSE(run.start());
  EXPECT_EQ(run.last_error.rfind("the servo PWM chip (PCA9685 at I2C address 0x40) did not start: ", 0), 0u) << run.last_error;
  EXPECT_NE(run.last_error.find(". Check its wiring and servo.pca9685_address."), std::string::npos) << run.last_error;
}

TEST(FirmwareSuperloop, BiasEstimatesConvergeOnTheIdealUnit) {
  SimRun run(SimRun::scenario("lab", sim::UnitPreset::ideal), fw::UnitConfig{}, 11);
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(600.0);
  const sim::TruthSample truth = run.unit.world().truth();
  const auto& g = run.loop->estimator().gyro_filter();
  const auto& a = run.loop->estimator().accel_filter();
  for (int s = 0; s < 2; ++s) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto k = static_cast<std::size_t>(s);
      EXPECT_LT(std::abs(g.bias(s)(axis) - truth.gyro_bias_radps[k](axis)), 4.0 * g.sigma(s)(axis)) << "gyro " << s << axis;
      EXPECT_LT(std::abs(a.bias(s)(axis) - truth.accel_bias_mps2[k](axis)), 4.0 * a.sigma(s)(axis)) << "accel " << s << axis;
    }
  }
}

}  // namespace
}  // namespace driftless::test

// driftless-pair-recording's construction: each sensor reads the level body's gravity through its
// own servo's rotation plus the recorded errors (sensor 2: backwards in time, axes turned), and the
// estimator run on the pair finds exactly the recorded biases.
#include <gtest/gtest.h>

#include <cmath>

#include "driftless/estimator/estimator.hpp"
#include "driftless/runfiles/mavlink_rows.hpp"
#include "pair_recording.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

using replay::SingleImuSample;

Eigen::Vector3d vec(const run::Vec3& v) { return {v[0], v[1], v[2]}; }

// A still sensor lying Z up with the sign convention of the reference recording (Z reads -1 g),
// constant biases and a slow, deterministic wiggle standing in for its noise.
std::vector<SingleImuSample> still_recording(std::size_t n) {
  std::vector<SingleImuSample> r(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double wiggle = 1e-4 * std::sin(0.37 * static_cast<double>(k));
    r[k].gyro_radps = {0.078 + wiggle, 0.0009 - wiggle, 0.019};
    r[k].accel_mps2 = {0.39, 0.69 + wiggle, -10.1};
    r[k].temp_c = 25.0 + 1e-3 * static_cast<double>(k);
  }
  return r;
}

TEST(ToolsPairRecording, TheLevelForceIsFoundWithItsSign) {
  const run::Vec3 force = replay::level_force_of(still_recording(10));
  EXPECT_EQ(force[0], 0.0);
  EXPECT_EQ(force[1], 0.0);
  EXPECT_EQ(force[2], -9.80665);
}

TEST(ToolsPairRecording, EachSensorReadsGravityThroughItsServoPlusTheRecordedErrors) {
  const std::vector<SingleImuSample> recording = still_recording(3000);  // 30 s at 100 Hz
  for (int pairing = 0; pairing < replay::kPairings; ++pairing) {
    replay::PairingOptions options;
    options.pairing = pairing;
    options.recorded_force_mps2 = replay::level_force_of(recording);
    const Eigen::Vector3d recorded_force = vec(options.recorded_force_mps2);
    const std::size_t n = recording.size();
    std::size_t k = 0;
    std::size_t moving = 0;
    replay::pair_recording(recording, options, [&](const run::RawRow& raw, const run::TruthRow& truth) {
      const double t = static_cast<double>(k) / options.sample_rate_hz;
      EXPECT_DOUBLE_EQ(raw.t_s, options.start_s + t);
      const est::ScheduleState state = est::schedule_at(options.schedule, t);
      for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(raw.command_rad[i], state.command_rad[i]);
        const bool forward = (i == 0) == (pairing < 2);
        const SingleImuSample& source = recording[forward ? k : n - 1 - k];
        Eigen::Vector3d gyro_error = vec(source.gyro_radps);
        Eigen::Vector3d accel_error = vec(source.accel_mps2) - recorded_force;
        const auto turn = [pairing](const Eigen::Vector3d& v) {
          return pairing % 2 == 0 ? Eigen::Vector3d(v.z(), v.x(), v.y()) : Eigen::Vector3d(v.y(), v.z(), v.x());
        };
        if (i == 1) {
          gyro_error = turn(gyro_error);
          accel_error = turn(accel_error);
        }
        const Eigen::Matrix3d to_body = est::sensor_to_body<double>(options.geometry, static_cast<int>(i), truth.theta_rad[i]);
        const Eigen::Vector3d force_b = to_body * (vec(raw.accel_mps2[i]) - accel_error);
        EXPECT_NEAR((force_b - Eigen::Vector3d(0.0, 0.0, 9.80665)).norm(), 0.0, 1e-12) << "sample " << k << " sensor " << i + 1;
        EXPECT_EQ(raw.temp_c[i], source.temp_c);
        if (std::abs(truth.theta_rad[i] - state.command_rad[i]) > 1e-12) {
          ++moving;  // in a move: the swing about the servo axis is in the gyro too
          const Eigen::Vector3d swing_b = to_body * (vec(raw.gyro_radps[i]) - gyro_error);
          EXPECT_NEAR(swing_b.cross(options.geometry.axis[i]).norm(), 0.0, 1e-9);
        } else {
          EXPECT_NEAR((vec(raw.gyro_radps[i]) - gyro_error).norm(), 0.0, 1e-15);
        }
      }
      EXPECT_EQ(vec(truth.omega_radps), Eigen::Vector3d::Zero());
      EXPECT_TRUE(std::isnan(truth.gyro_bias_radps[0][0]));  // a real part's bias is not known
      ++k;
    });
    EXPECT_EQ(k, n);
    EXPECT_GT(moving, 0u);
    EXPECT_LT(moving, n / 5);  // a move takes 0.5 s of every 5 s dwell
  }
}

// Constant recorded errors (no noise at all): the estimator, as the replay runs it, finds sensor
// 1's biases as recorded and sensor 2's turned, and its output is the level body's gravity.
TEST(ToolsPairRecording, TheEstimatorFindsTheRecordedBiases) {
  std::vector<SingleImuSample> recording(12000);  // 120 s
  for (SingleImuSample& s : recording) {
    s.gyro_radps = {0.078, 0.0009, 0.019};
    s.accel_mps2 = {0.39, 0.69, -10.1};
    s.temp_c = 25.0;
  }
  replay::PairingOptions options;
  options.recorded_force_mps2 = replay::level_force_of(recording);
  est::EstimatorConfig config;
  config.sample_rate_hz = options.sample_rate_hz;
  est::Estimator<double> estimator(config);
  est::EstimatorOutput last;
  replay::pair_recording(recording, options,
                         [&](const run::RawRow& raw, const run::TruthRow&) { last = estimator.step(run::estimator_input(raw)); });
  const Eigen::Vector3d gyro1(0.078, 0.0009, 0.019);
  const Eigen::Vector3d accel1(0.39, 0.69, -10.1 + 9.80665);
  EXPECT_NEAR((estimator.gyro_filter().bias(0) - gyro1).norm(), 0.0, 1e-6);
  EXPECT_NEAR((estimator.gyro_filter().bias(1) - Eigen::Vector3d(gyro1.z(), gyro1.x(), gyro1.y())).norm(), 0.0, 1e-6);
  EXPECT_NEAR((estimator.accel_filter().bias(0) - accel1).norm(), 0.0, 1e-5);
  EXPECT_NEAR((estimator.accel_filter().bias(1) - Eigen::Vector3d(accel1.z(), accel1.x(), accel1.y())).norm(), 0.0, 1e-5);
  EXPECT_NEAR(last.gyro_radps.norm(), 0.0, 1e-6);
  EXPECT_NEAR((last.accel_mps2 - Eigen::Vector3d(0.0, 0.0, 9.80665)).norm(), 0.0, 1e-5);
}

// The three programs as docs/results.md runs them on the reference recording: paired, replayed
// (the replay says what noise it found) and reported in the bench's 100 s windows.
TEST(ToolsPairRecording, PairedReplayedAndScoredInWindows) {
  const fs::path dir = scratch_dir();
  {
    std::ofstream still(dir / "still.csv");
    still << "t_s,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,acc_z_g,temp_C\n";
    Lcg noise(11);
    for (int k = 0; k < 25000; ++k) {  // 250 s at 100 Hz: one whole window in the second half
      still << k / 100.0 << ',' << 4.5 + 0.1 * noise.uniform() << ',' << 0.05 + 0.1 * noise.uniform() << ','
            << 1.1 + 0.1 * noise.uniform() << ',' << 0.04 + 0.004 * noise.uniform() << ',' << 0.07 + 0.004 * noise.uniform()
            << ',' << -1.03 + 0.004 * noise.uniform() << ",25.3\n";
    }
  }
  std::ofstream(dir / "rate100.toml") << "sample_rate_hz = 100\n";
  ASSERT_EQ(run_tool(DRIFTLESS_PAIR_RECORDING_EXE " " + quoted(dir / "still.csv") + " --out " + quoted(dir / "paired"), dir), 0)
      << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stdout.txt").find("25000 samples at 100 Hz"), std::string::npos) << read_text(dir / "stdout.txt");
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " " + quoted(dir / "paired" / "raw.csv") + " --uncalibrated --config " +
                         quoted(dir / "rate100.toml") + " --out " + quoted(dir / "paired" / "replay"), dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string replay = read_text(dir / "stdout.txt");
  EXPECT_NE(replay.find("white-noise density found in the data"), std::string::npos) << replay;
  EXPECT_NE(replay.find("in use"), std::string::npos) << replay;
  ASSERT_EQ(run_tool(DRIFTLESS_REPORT_EXE " " + quoted(dir / "paired" / "replay") + " --truth " + quoted(dir / "paired" / "truth.csv"), dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string md = read_text(dir / "paired" / "replay" / "summary.md");
  EXPECT_NE(md.find("In 1 whole 100 s windows"), std::string::npos) << md;
  EXPECT_NE(md.find("| norm | **"), std::string::npos) << md;
  // A missing column is named.
  std::ofstream(dir / "bad.csv") << "gyro_x_dps,gyro_y_dps\n1,2\n";
  EXPECT_EQ(run_tool(DRIFTLESS_PAIR_RECORDING_EXE " " + quoted(dir / "bad.csv") + " --out " + quoted(dir / "bad"), dir), 1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("gyro_z_dps"), std::string::npos) << read_text(dir / "stderr.txt");
}

TEST(ToolsPairRecording, OptionsThatCannotWorkAreRefused) {
  const std::vector<SingleImuSample> recording = still_recording(100);
  const auto nothing = [](const run::RawRow&, const run::TruthRow&) {};
  replay::PairingOptions bad;
  bad.sample_rate_hz = 0.0;
  EXPECT_THROW(replay::pair_recording(recording, bad, nothing), std::invalid_argument);
  bad = {};
  bad.move_s = 2.0;  // longer than the settle time: the estimator would use a sensor still moving
  EXPECT_THROW(replay::pair_recording(recording, bad, nothing), std::invalid_argument);
  EXPECT_THROW(replay::pair_recording(still_recording(1), replay::PairingOptions{}, nothing), std::invalid_argument);
  bad = {};
  bad.pairing = replay::kPairings;
  EXPECT_THROW(replay::pair_recording(recording, bad, nothing), std::invalid_argument);
}

}  // namespace
}  // namespace driftless::tools_test

// Record, fit, compare: the firmware runs the simulated calibration rig, driftless-calibrate's
// library fits the recording, and the result is scored against the simulator's true parameters
// in the fit's gauge.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <variant>

#include <unistd.h>

#include <Eigen/Geometry>

#include "common/program_launcher.hpp"
#include "driftless/calibrate/calibration_fit.hpp"
#include "driftless/calibrate/procedure_data.hpp"
#include "driftless/calibrate/recording.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/sim_hal/calibration_truth.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "procedure_simulator.hpp"

namespace driftless::cal {
namespace {

namespace fs = std::filesystem;

// The unit the firmware builds for the scenario (composed by the same SimBoard), so its
// calibration_truth() is the recorded unit's. The end points are taken at
// the angles the firmware really commanded (the PCA9685's pulse resolution puts them a little
// off ±90°), which the fit reports as the end points' angle_rad.
std::array<test::TrueSensor, 2> simulator_truth(std::uint64_t seed, const fw::UnitConfig& config,
                                                const std::array<std::array<double, 2>, 2>& commanded_rad, double& latitude_deg) {
  std::optional<sim::Scenario> scenario = sim::make_scenario("calibration-rig", sim::UnitPreset::datasheet);
  EXPECT_TRUE(scenario);
  latitude_deg = scenario->unit.world.latitude_rad * 180.0 / 3.141592653589793;
  const simboard::SimBoard board(scenario->unit, config, seed);
  const sim::SimUnit& unit = board.unit();
  const sim::UnitCalibrationTruth truth = unit.calibration_truth();
  std::array<test::TrueSensor, 2> out;
  for (std::size_t i = 0; i < 2; ++i) {
    out[i].accel_scale = truth.sensor[i].accel_scale_misalignment;
    out[i].gyro_scale = truth.sensor[i].gyro_scale_misalignment;
    out[i].g_sensitivity = truth.sensor[i].g_sensitivity;
    for (std::size_t e = 0; e < 2; ++e) {
      const double settled = sim::true_settled_angle_rad(unit.world(), static_cast<int>(i), commanded_rad[i][e]);
      out[i].end_rotation[e] =
          Eigen::AngleAxisd(settled, truth.sensor[i].servo_axis_b).toRotationMatrix() * truth.sensor[i].mounting;
    }
  }
  return out;
}

// Normalised errors (estimate − truth)/σ of one parameter group over sensors and seeds.
struct Group {
  const char* name;
  double sum_squares = 0.0;
  double max_abs = 0.0;
  int count = 0;
  void add(double z) {
    sum_squares += z * z;
    max_abs = std::max(max_abs, std::abs(z));
    ++count;
  }
  void add(const Group& other) {
    sum_squares += other.sum_squares;
    max_abs = std::max(max_abs, other.max_abs);
    count += other.count;
  }
  double rms() const { return std::sqrt(sum_squares / count); }
  void print(const char* what) const {
    std::printf("%-8s %-10s normalised errors over %2d elements: RMS %.2f, max |z| %.2f\n", what, name, count, rms(), max_abs);
  }
};

// Runs the firmware's calibration-rig scenario with `seed`, fits it and adds the normalised
// errors against the simulator's truth to the groups [C_a, C_g, G, end points].
void fit_and_score(std::uint64_t seed, std::array<Group, 4>& groups) {
  const fs::path folder = fs::temp_directory_path() /
                          ("driftless_calibrate_rig_" + std::to_string(::getpid()) + "_" + std::to_string(seed));
  fs::create_directories(folder);
  const fs::path tlog = folder / "cal.tlog";
  const std::string command = driftless::test::shell_launcher_prefix() + DRIFTLESS_FIRMWARE_EXE + " --scenario calibration-rig --uncalibrated --seed " +
                              std::to_string(seed) + " --serial none --record " + tlog.string() + " --quiet > " +
                              (folder / "firmware.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const fw::UnitConfig config;
  const std::optional<sim::Scenario> scenario = sim::make_scenario("calibration-rig", sim::UnitPreset::datasheet);
  ASSERT_TRUE(scenario);
  ProcedureSettings settings;
  settings.latitude_deg = scenario->unit.world.latitude_rad * 180.0 / 3.141592653589793;
  const Recording recording = read_calibration_recording(tlog);
  fs::remove_all(folder);
  const CalibrationFit fit = fit_calibration(extract_procedure({recording}, config.estimator, settings), config.estimator, settings);
  double latitude_deg = 0.0;
  const std::array<test::TrueSensor, 2> truth = simulator_truth(
      seed, config, {fit.file.calibration.endpoints[0]->angle_rad, fit.file.calibration.endpoints[1]->angle_rad}, latitude_deg);
  EXPECT_EQ(latitude_deg, settings.latitude_deg);
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  std::fputs(format_fit_summary(fit).c_str(), stdout);

  for (std::size_t i = 0; i < 2; ++i) {
    const test::GaugeTruth t = test::in_symmetric_gauge(truth[i]);
    const est::SensorCalibration& c = fit.file.calibration.sensors[i];
    const fw::SensorCalibrationSigma& s = fit.file.sigma[i];
    const auto score = [&](Group& group, const Eigen::Matrix3d& est, const Eigen::Matrix3d& tru, const Eigen::Matrix3d& sd,
                           bool symmetric) {
      for (int r = 0; r < 3; ++r)
        for (int col = symmetric ? r : 0; col < 3; ++col) group.add((est(r, col) - tru(r, col)) / sd(r, col));
    };
    score(groups[0], c.accel_scale_misalignment, t.accel_scale, s.accel_scale_misalignment, true);
    score(groups[1], c.gyro_scale_misalignment, t.gyro_scale, s.gyro_scale_misalignment, false);
    score(groups[2], c.gyro_g_sensitivity, t.g_sensitivity, s.gyro_g_sensitivity, false);
    for (std::size_t e = 0; e < 2; ++e) {
      const Eigen::AngleAxisd error(fit.file.calibration.endpoints[i]->sensor_to_body[e] * t.end_rotation[e].transpose());
      const Eigen::Vector3d z = (error.angle() * error.axis()).cwiseQuotient(fit.file.endpoint_sigma[i].rotation_rad[e]);
      for (int a = 0; a < 3; ++a) groups[3].add(z(a));
    }
  }
}

// Two units (seeds), so that an honest sigma has a fair chance to show as one: the firmware's
// simulated servo lands ±0.2° differently on every move, which the fit models per dwell.
TEST(CalibrateRig, FitOfTheSimulatedRigMatchesTheTrueParameters) {
  const std::array<Group, 4> empty{Group{"C_a"}, Group{"C_g"}, Group{"G"}, Group{"end points"}};
  std::array<Group, 4> groups = empty;
  for (std::uint64_t seed : {3, 4}) {
    std::array<Group, 4> of_seed = empty;
    fit_and_score(seed, of_seed);
    if (HasFatalFailure()) return;
    const std::string what = "seed " + std::to_string(seed);
    for (std::size_t k = 0; k < groups.size(); ++k) {
      of_seed[k].print(what.c_str());
      groups[k].add(of_seed[k]);
    }
  }
  for (const Group& g : groups) {
    g.print("all");
    EXPECT_LT(g.max_abs, 4.5) << g.name;
    EXPECT_GT(g.rms(), 0.5) << g.name << ": sigmas too pessimistic";
    EXPECT_LT(g.rms(), 1.5) << g.name << ": sigmas too optimistic";
  }
}

}  // namespace
}  // namespace driftless::cal

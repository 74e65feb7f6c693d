// The fit recovers known parameters from a simulated procedure, and its sigmas are honest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>

#include "driftless/calibrate/calibration_fit.hpp"
#include "driftless/calibrate/procedure_data.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "procedure_simulator.hpp"

namespace driftless::cal {
namespace {

ProcedureSettings settings_for(const test::SimulatorOptions& o) {
  ProcedureSettings s;
  s.latitude_deg = o.latitude_deg;
  s.table_rate_dps = 30.0;
  return s;
}

// Normalised errors, by group (C_a, C_g, G, end points) so no group hides behind the others.
struct NormalizedErrors {
  std::vector<double> z;
  double max_abs = 0.0;
  void add(double estimate, double truth, double sigma) {
    ASSERT_GT(sigma, 0.0);
    z.push_back((estimate - truth) / sigma);
    max_abs = std::max(max_abs, std::abs(z.back()));
  }
  double rms() const {
    double sum = 0.0;
    for (double v : z) sum += v * v;
    return std::sqrt(sum / static_cast<double>(z.size()));
  }
};

// Every fitted parameter against the truth in the fit's gauge, in units of its own sigma.
struct ErrorGroups {
  NormalizedErrors accel, gyro, g_sensitivity, ends;
};

void collect(const CalibrationFit& fit, const test::SimulatedProcedure& sim, ErrorGroups& groups) {
  for (std::size_t i = 0; i < 2; ++i) {
    const test::GaugeTruth truth = test::in_symmetric_gauge(sim.truth[i]);
    const est::SensorCalibration& c = fit.file.calibration.sensors[i];
    const fw::SensorCalibrationSigma& s = fit.file.sigma[i];
    for (int r = 0; r < 3; ++r) {
      for (int col = 0; col < 3; ++col) {
        if (col >= r) {
          groups.accel.add(c.accel_scale_misalignment(r, col), truth.accel_scale(r, col), s.accel_scale_misalignment(r, col));
        }
        groups.gyro.add(c.gyro_scale_misalignment(r, col), truth.gyro_scale(r, col), s.gyro_scale_misalignment(r, col));
        groups.g_sensitivity.add(c.gyro_g_sensitivity(r, col), truth.g_sensitivity(r, col), s.gyro_g_sensitivity(r, col));
      }
    }
    EXPECT_TRUE(c.accel_scale_misalignment.isApprox(c.accel_scale_misalignment.transpose(), 1e-12));
    for (std::size_t e = 0; e < 2; ++e) {
      const Eigen::AngleAxisd error(fit.file.calibration.endpoints[i]->sensor_to_body[e] * truth.end_rotation[e].transpose());
      const Eigen::Vector3d v = error.angle() * error.axis();
      for (int a = 0; a < 3; ++a) groups.ends.add(v(a), 0.0, fit.file.endpoint_sigma[i].rotation_rad[e](a));
    }
  }
}

TEST(CalibrateFit, RecoversTheSimulatedParametersWithinHonestSigmas) {
  const fw::UnitConfig config;
  ErrorGroups groups;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    test::SimulatorOptions o;
    o.seed = seed;
    const test::SimulatedProcedure sim = test::simulate_procedure(o, config.estimator);
    const ProcedureData data = extract_procedure({sim.recording}, config.estimator, settings_for(o));
    const CalibrationFit fit = fit_calibration(data, config.estimator, settings_for(o));
    collect(fit, sim, groups);
    // The landings' spread is estimated, not configured: uniform ±0.2° has σ = 0.2°/√3. About 20
    // dwells per sensor show their landing to the accelerometer, so the estimate scatters by ~10 %.
    for (std::size_t i = 0; i < 2; ++i) {
      const SensorFitReport& r = fit.report[i];
      EXPECT_NEAR(r.landing_sigma_rad / (o.servo_repeatability_deg * std::numbers::pi / 180.0 / std::sqrt(3.0)), 1.0, 0.35);
      // The file carries it: the running estimator's prior for every landing of this servo.
      EXPECT_EQ(fit.file.calibration.landing_sigma_rad[i], r.landing_sigma_rad);
    }
    if (seed == 1) std::fputs(format_fit_summary(fit).c_str(), stdout);
  }
  const std::pair<const char*, const NormalizedErrors*> all[] = {
      {"C_a", &groups.accel}, {"C_g", &groups.gyro}, {"G", &groups.g_sensitivity}, {"end points", &groups.ends}};
  for (const auto& [name, errors] : all) {
    std::printf("normalised errors %-10s %3zu values, RMS %.2f, max |z| %.2f\n", name, errors->z.size(), errors->rms(),
                errors->max_abs);
    EXPECT_GT(errors->rms(), 0.5) << name;
    EXPECT_LT(errors->rms(), 1.5) << name;
    EXPECT_LT(errors->max_abs, 4.5) << name;
  }
}

// Two power-ons, each a subset of the orientations: each recording gets its own bias chain,
// and together they determine everything one recording would.
TEST(CalibrateFit, CombinesRecordingsOfPartsOfTheProcedure) {
  const fw::UnitConfig config;
  test::SimulatorOptions first;
  first.seed = 11;
  first.steps = {{0}, {1}, {2}};
  const test::SimulatedProcedure a = test::simulate_procedure(first, config.estimator);
  test::SimulatorOptions second = first;
  second.steps = {{3}, {4}, {5}};
  std::array<test::TrueSensor, 2> unit = a.truth;
  for (auto& s : unit) s.gyro_bias += Eigen::Vector3d(0.01, -0.02, 0.03);  // a new turn-on bias
  const test::SimulatedProcedure b = test::simulate_procedure(second, config.estimator, unit);
  const ProcedureSettings s = settings_for(first);
  const ProcedureData data = extract_procedure({a.recording, b.recording}, config.estimator, s);
  EXPECT_EQ(data.runs, 2);
  const CalibrationFit fit = fit_calibration(data, config.estimator, s);
  ErrorGroups groups;
  collect(fit, a, groups);
  for (const NormalizedErrors* e : {&groups.accel, &groups.gyro, &groups.g_sensitivity, &groups.ends}) {
    EXPECT_LT(e->max_abs, 4.5);
  }
}

TEST(CalibrateFit, WrittenFileLoadsBackIdentical) {
  const fw::UnitConfig config;
  test::SimulatorOptions o;
  o.seed = 5;
  const test::SimulatedProcedure sim = test::simulate_procedure(o, config.estimator);
  CalibrationFit fit = fit_calibration(extract_procedure({sim.recording}, config.estimator, settings_for(o)),
                                       config.estimator, settings_for(o));
  fit.file.created_utc = "2026-01-02T03:04:05Z";
  fit.file.tool = "calibrate_tests";
  fit.file.recordings = {"simulated.tlog"};
  const std::string path = (std::filesystem::temp_directory_path() / "driftless_calibrate_roundtrip.toml").string();
  std::string error;
  ASSERT_TRUE(fw::write_calibration_file(path, fit.file, error)) << error;
  const fw::CalibrationLoad load = fw::load_calibration_file(path);
  std::filesystem::remove(path);
  for (const auto& issue : load.issues) ADD_FAILURE() << fw::format_issue(issue);
  ASSERT_TRUE(load.file);
  const fw::CalibrationFile& back = *load.file;
  EXPECT_EQ(back.calibration.id, fit.file.calibration.id);
  EXPECT_EQ(back.calibration.id, est::calibration_id(back.calibration));
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& want = fit.file.calibration.sensors[i];
    const auto& got = back.calibration.sensors[i];
    EXPECT_EQ(got.accel_scale_misalignment, want.accel_scale_misalignment);
    EXPECT_EQ(got.gyro_scale_misalignment, want.gyro_scale_misalignment);
    EXPECT_EQ(got.gyro_g_sensitivity, want.gyro_g_sensitivity);
    ASSERT_TRUE(back.calibration.endpoints[i]);
    for (std::size_t e = 0; e < 2; ++e) {
      EXPECT_EQ(back.calibration.endpoints[i]->angle_rad[e], fit.file.calibration.endpoints[i]->angle_rad[e]);
      EXPECT_EQ(back.calibration.endpoints[i]->sensor_to_body[e], fit.file.calibration.endpoints[i]->sensor_to_body[e]);
      EXPECT_EQ(back.endpoint_sigma[i].rotation_rad[e], fit.file.endpoint_sigma[i].rotation_rad[e]);
    }
    ASSERT_TRUE(back.calibration.landing_sigma_rad[i]);
    EXPECT_EQ(back.calibration.landing_sigma_rad[i], fit.file.calibration.landing_sigma_rad[i]);
    EXPECT_EQ(back.sigma[i].accel_scale_misalignment, fit.file.sigma[i].accel_scale_misalignment);
    EXPECT_EQ(back.sigma[i].gyro_scale_misalignment, fit.file.sigma[i].gyro_scale_misalignment);
    EXPECT_EQ(back.sigma[i].gyro_g_sensitivity, fit.file.sigma[i].gyro_g_sensitivity);
    EXPECT_EQ(back.residuals.accel_rest_rms_mps2[i], fit.file.residuals.accel_rest_rms_mps2[i]);
    EXPECT_EQ(back.residuals.gyro_rest_rms_radps[i], fit.file.residuals.gyro_rest_rms_radps[i]);
    EXPECT_EQ(back.residuals.gyro_swing_rms_radps[i], fit.file.residuals.gyro_swing_rms_radps[i]);
    EXPECT_EQ(back.residuals.rest_windows[i], fit.file.residuals.rest_windows[i]);
    EXPECT_EQ(back.residuals.swing_windows[i], fit.file.residuals.swing_windows[i]);
  }
  EXPECT_EQ(back.created_utc, fit.file.created_utc);
  EXPECT_EQ(back.tool, fit.file.tool);
  EXPECT_EQ(back.recordings, fit.file.recordings);
  EXPECT_EQ(back.latitude_deg, fit.file.latitude_deg);
  EXPECT_EQ(back.table_rate_dps, fit.file.table_rate_dps);
}

}  // namespace
}  // namespace driftless::cal

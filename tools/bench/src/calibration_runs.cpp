#include "calibration_runs.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include "driftless/calibrate/procedure_data.hpp"
#include "driftless/firmware/superloop.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/calibration_truth.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "world_variants.hpp"

namespace driftless::bench {
namespace {

// What driftless-recv would write to raw.csv, sample by sample.
class RawRecorder final : public fw::SampleObserver {
 public:
  void on_sample(const fw::StreamSample& s, const fw::UnitEstimatorOutput&) override {
    run::RawRow row;
    row.t_s = s.input.t_s;
    for (std::size_t k = 0; k < 2; ++k) {
      row.command_rad[k] = s.input.command_rad[k];
      for (int a = 0; a < 3; ++a) {
        row.gyro_radps[k][static_cast<std::size_t>(a)] = s.input.gyro_radps[k](a);
        row.accel_mps2[k][static_cast<std::size_t>(a)] = s.input.accel_mps2[k](a);
      }
      row.temp_c[k] = s.temp_c[k];
    }
    recording.rows.push_back(row);
  }
  cal::Recording recording;
};

// The truth in the fit's gauge, with the end points at the angles the fit found the firmware using.
est::Calibration truth_in_gauge(const sim::World& world, const est::Calibration& fitted) {
  const sim::UnitCalibrationTruth truth = sim::calibration_truth(world);
  EndAngles angle{}, true_angle{};
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    for (std::size_t e = 0; e < 2; ++e) {
      angle[k][e] = fitted.endpoints[k] ? fitted.endpoints[k]->angle_rad[e] : truth.sensor[k].commanded_angle_rad[e];
      true_angle[k][e] = sim::true_settled_angle_rad(world, i, angle[k][e]);
    }
  }
  return truth_calibration(truth, angle, true_angle);
}

void accumulate(FitCheck& check, std::size_t group, std::size_t sensor, double error, double sigma, double& sum_sq,
                double& sum_sq_si, int& n) {
  const double z = sigma > 0.0 ? std::abs(error) / sigma : std::numeric_limits<double>::infinity();
  check.worst_sigma[group][sensor] = std::max(check.worst_sigma[group][sensor], z);
  sum_sq += z * z;
  sum_sq_si += error * error;
  ++n;
}

FitCheck check_fit(const cal::CalibrationFit& fit, const est::Calibration& truth) {
  FitCheck check;
  const est::Calibration& c = fit.file.calibration;
  for (std::size_t k = 0; k < 2; ++k) {
    const std::array<std::pair<const Eigen::Matrix3d*, const Eigen::Matrix3d*>, 3> fitted{
        {{&c.sensors[k].accel_scale_misalignment, &fit.file.sigma[k].accel_scale_misalignment},
         {&c.sensors[k].gyro_scale_misalignment, &fit.file.sigma[k].gyro_scale_misalignment},
         {&c.sensors[k].gyro_g_sensitivity, &fit.file.sigma[k].gyro_g_sensitivity}}};
    const std::array<const Eigen::Matrix3d*, 3> truths{&truth.sensors[k].accel_scale_misalignment,
                                                       &truth.sensors[k].gyro_scale_misalignment,
                                                       &truth.sensors[k].gyro_g_sensitivity};
    for (std::size_t g = 0; g < 3; ++g) {
      double sum_sq = 0.0, sum_sq_si = 0.0;
      int n = 0;
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col)
          accumulate(check, g, k, (*fitted[g].first)(r, col) - (*truths[g])(r, col), (*fitted[g].second)(r, col), sum_sq,
                     sum_sq_si, n);
      check.rms_sigma[g][k] = std::sqrt(sum_sq / n);
      check.rms_error[g][k] = std::sqrt(sum_sq_si / n);
    }
    double sum_sq = 0.0, sum_sq_si = 0.0;
    int n = 0;
    for (std::size_t e = 0; e < 2; ++e) {
      if (!c.endpoints[k] || !truth.endpoints[k]) continue;
      // The rotation error as a small rotation vector about the body axes.
      const Eigen::AngleAxisd d(c.endpoints[k]->sensor_to_body[e] * truth.endpoints[k]->sensor_to_body[e].transpose());
      const Eigen::Vector3d v = d.angle() * d.axis();
      for (int a = 0; a < 3; ++a)
        accumulate(check, 3, k, v(a), fit.file.endpoint_sigma[k].rotation_rad[e](a), sum_sq, sum_sq_si, n);
    }
    check.rms_sigma[3][k] = n > 0 ? std::sqrt(sum_sq / n) : 0.0;
    check.rms_error[3][k] = n > 0 ? std::sqrt(sum_sq_si / n) : 0.0;
  }
  return check;
}

}  // namespace

std::string fit_check_markdown(const std::vector<UnitCalibration>& units, std::uint64_t rig_seed_offset) {
  if (units.empty()) return {};
  // Edge units per group: scale/misalignment in ppm, G in °/h per g, end points in arcseconds.
  constexpr std::array<double, 4> kEdgeScale{1e6, 1e6, 180.0 / 3.14159265358979323846 * 3600.0 * 9.80665,
                                             180.0 / 3.14159265358979323846 * 3600.0};
  constexpr std::array<const char*, 4> kEdgeUnit{"ppm", "ppm", "°/h per g", "arcsec"};
  std::string out = fmt::format(
      "\n### Calibration fit against the truth\n\n{} units, each calibrated from its own calibration-rig run "
      "(run seed = unit seed + {}), compared element by element with the simulator's true parameters in the same gauge "
      "(C_a symmetric). |error|/σ uses the σ the fit reports: RMS near 1 means the reported uncertainty is honest.\n\n"
      "| parameters | sensor | RMS error / σ | worst error / σ | RMS error |\n|---|---|---|---|---|\n",
      units.size(), rig_seed_offset);
  for (std::size_t g = 0; g < 4; ++g) {
    for (std::size_t k = 0; k < 2; ++k) {
      double sum_sq_sigma = 0.0, worst = 0.0, sum_sq = 0.0;
      for (const UnitCalibration& u : units) {
        sum_sq_sigma += u.check.rms_sigma[g][k] * u.check.rms_sigma[g][k];
        worst = std::max(worst, u.check.worst_sigma[g][k]);
        sum_sq += u.check.rms_error[g][k] * u.check.rms_error[g][k];
      }
      const double n = static_cast<double>(units.size());
      out += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.3g} {} |\n", kFitGroups[g], k + 1, std::sqrt(sum_sq_sigma / n), worst,
                         std::sqrt(sum_sq / n) * kEdgeScale[g], kEdgeUnit[g]);
    }
  }
  return out;
}

UnitCalibration calibrate_unit(sim::UnitPreset preset, const std::string& variant, std::uint64_t unit_seed,
                               std::uint64_t rig_run_seed) {
  const auto wall_start = std::chrono::steady_clock::now();
  UnitCalibration out;
  auto scenario = sim::make_scenario("calibration-rig", preset);
  if (!scenario) {
    out.error = "this build has no calibration-rig scenario";
    return out;
  }
  if (!apply_variant(variant, scenario->unit)) {
    out.error = "unknown variant '" + variant + "'";
    return out;
  }
  scenario->unit.unit_seed = unit_seed;
  const fw::UnitConfig config;
  simboard::SimBoard sim(scenario->unit, config, rig_run_seed);
  fw::Superloop loop(sim.board(), config);
  RawRecorder recorder;
  recorder.recording.source = "calibration rig (in memory)";
  loop.set_observer(&recorder);
  if (!loop.start(out.error)) return out;
  sim.run_until(loop, loop.boot_time() + hal::from_seconds(scenario->default_duration_s));

  cal::ProcedureSettings settings;
  settings.latitude_deg = scenario->unit.world.latitude_rad * 180.0 / 3.14159265358979323846;
  try {
    const cal::ProcedureData data = cal::extract_procedure({recorder.recording}, config.estimator, settings);
    out.fit = cal::fit_calibration(data, config.estimator, settings);
  } catch (const std::exception& e) {
    out.error = std::string("calibration fit: ") + e.what();
    return out;
  }
  out.calibration = out.fit.file.calibration;
  out.check = check_fit(out.fit, truth_in_gauge(sim.unit().world(), out.calibration));
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace driftless::bench

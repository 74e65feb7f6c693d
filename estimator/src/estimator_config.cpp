#include "driftless/estimator/estimator_config.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace driftless::est {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

std::string indexed(const std::string& field, std::size_t i) { return field + std::to_string(i + 1); }

// "34.9066 rad/s/√Hz (the part's largest full-scale range)": six significant digits are what a
// person reads (std::to_string would print 34.906585).
std::string fmt_bound(double value, const char* unit, const char* per) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 6).ptr;
  return std::string(text, end) + " " + unit + per + " (the part's largest full-scale range)";
}

// The filter squares these and multiplies them by the sample rate, in float on a microcontroller.
// Bounding them by the largest full-scale range of the part (and the noise density from below)
// keeps every product finite and non-zero; anything outside is a unit mistake, not a sensor.
struct FilterBounds {
  double full_scale;  // the part's largest range, in the filter's units (rad/s or m/s²)
  const char* unit;
};
constexpr FilterBounds kGyroBounds{2000.0 * 3.14159265358979323846 / 180.0, "rad/s"};
constexpr FilterBounds kAccelBounds{16.0 * 9.80665, "m/s²"};
constexpr double kMinNoiseDensity = 1e-10;  // far below any MEMS part; keeps R away from zero

bool within(double v, double min, double max) { return std::isfinite(v) && v >= min && v <= max; }

void check_filter(const BiasFilterConfig& f, const std::string& prefix, const FilterBounds& bounds,
                  std::vector<ConfigError>& errors) {
  const double top = bounds.full_scale;
  const auto at_most = [&](const char* per) { return fmt_bound(top, bounds.unit, per); };
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    if (!within(f.noise_density[i], kMinNoiseDensity, top))
      errors.push_back({indexed(prefix + ".noise_density", i), "must be from 1e-10 to " + at_most("/√Hz")});
    if (!within(f.bias_random_walk[i], 0.0, top))
      errors.push_back({indexed(prefix + ".bias_random_walk", i), "must be from 0 to " + at_most("/s/√Hz")});
  }
  // Its steady variance k²·τ/2 must stay finite in float; 1e9 s is 32 years, longer than any run.
  if (!within(f.bias_correlation_time_s, 0.0, 1e9))
    errors.push_back({prefix + ".bias_correlation_time_s", "must be zero (random walk) or a time up to 1e9 s"});
  if (!(positive_finite(f.initial_sigma) && f.initial_sigma <= top))
    errors.push_back({prefix + ".initial_sigma", "must be above 0 and at most " + at_most("")});
  if (!positive_finite(f.gate_chi2)) errors.push_back({prefix + ".gate_chi2", "must be positive"});
  if (f.max_consecutive_rejections < 1)
    errors.push_back({prefix + ".max_consecutive_rejections", "must be at least 1"});
  if (!within(f.recovery_sigma, 0.0, top)) errors.push_back({prefix + ".recovery_sigma", "must be from 0 to " + at_most("")});
  if (!within(f.temperature_coefficient_sigma, 0.0, top))
    errors.push_back({prefix + ".temperature_coefficient_sigma", "must be from 0 (off) to " + at_most("/°C")});
  if (!within(f.temperature_coefficient_walk, 0.0, top))
    errors.push_back({prefix + ".temperature_coefficient_walk", "must be from 0 to " + at_most("/°C/√s")});
  // Beyond 10 °C the coefficients would miss most of a warm-up.
  if (!within(f.temperature_deadband_c, 0.0, 10.0))
    errors.push_back({prefix + ".temperature_deadband_c", "must be from 0 to 10 °C (0: the coefficients see every change)"});
}

bool is_rotation(const Eigen::Matrix3d& m) {
  return m.allFinite() && (m.transpose() * m - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         std::abs(m.determinant() - 1.0) < 1e-6;
}

constexpr double kMaxEndpointDeviationRad = 5.0 * 3.14159265358979323846 / 180.0;
constexpr double kMaxLandingSigmaRad = 3.0 * 3.14159265358979323846 / 180.0;

bool plausible_scale_matrix(const Eigen::Matrix3d& m) {
  return m.allFinite() && (m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 0.2;
}

}  // namespace

void apply_calibration(const Calibration& calibration, EstimatorConfig& config) {
  config.sensor_calibration = calibration.sensors;
  config.geometry.endpoints = calibration.endpoints;
  config.geometry.measured_landing_sigma_rad = calibration.landing_sigma_rad;
  config.calibration_id = calibration.id;
}

std::array<double, kSensorCount> landing_sigma_in_use(const EstimatorConfig& config) {
  const Geometry& g = config.geometry;
  const bool calibrated = g.endpoints[0].has_value() && g.endpoints[1].has_value();
  if (!calibrated || !(g.landing_sigma_rad > 0.0)) return {0.0, 0.0};
  return {g.measured_landing_sigma_rad[0].value_or(g.landing_sigma_rad), g.measured_landing_sigma_rad[1].value_or(g.landing_sigma_rad)};
}

int observability_rank(const Geometry& geometry, double amplitude_rad) {
  Eigen::Matrix<double, 12, 6> stacked;
  for (std::size_t state = 0; state < 4; ++state) {
    const double theta1 = kStateSigns[state][0] * amplitude_rad;
    const double theta2 = kStateSigns[state][1] * amplitude_rad;
    stacked.block<3, 3>(3 * static_cast<Eigen::Index>(state), 0) = sensor_to_body<double>(geometry, 0, theta1);
    stacked.block<3, 3>(3 * static_cast<Eigen::Index>(state), 3) = -sensor_to_body<double>(geometry, 1, theta2);
  }
  // Rank-revealing QR rather than an SVD: GCC 12 for armhf reports JacobiSVD's own members as
  // maybe-uninitialized (a false positive that -Werror turns into a failed build).
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 12, 6>> qr(stacked);
  qr.setThreshold(1e-9);  // relative to the largest pivot
  return static_cast<int>(qr.rank());
}

std::vector<ConfigError> validate(const EstimatorConfig& c) {
  std::vector<ConfigError> errors;
  if (!positive_finite(c.sample_rate_hz)) errors.push_back({"sample_rate_hz", "must be a positive rate in Hz"});
  // A time constant of a sample or less is no mean; beyond an hour a step would be flagged never.
  if (!within(c.step_detector.time_constant_s, 0.05, 3600.0))
    errors.push_back({"step_detector.time_constant_s", "must be from 0.05 to 3600 s"});
  if (!within(c.step_detector.threshold, 1.0, 1e6))
    errors.push_back({"step_detector.threshold", "must be a chi-square value from 1 to 1e6"});
  if (!within(c.step_detector.widen_factor, 0.0, 100.0))
    errors.push_back({"step_detector.widen_factor", "must be from 0 to 100"});
  // Two clusters must fit in a dwell's settled part, and a cluster must hold at least two samples.
  const double settled_s = c.schedule.dwell_s - c.schedule.settle_s;
  if (!(std::isfinite(c.noise_tuning.cluster_s) && c.noise_tuning.cluster_s * c.sample_rate_hz >= 2.0 &&
        2.0 * c.noise_tuning.cluster_s <= settled_s))
    errors.push_back({"noise_tuning.cluster_s",
                      "must hold at least 2 samples, and two of them must fit in schedule.dwell_s - schedule.settle_s"});
  if (c.noise_tuning.min_pairs < 1) errors.push_back({"noise_tuning.min_pairs", "must be at least 1"});
  if (c.noise_tuning.memory_pairs < 1) errors.push_back({"noise_tuning.memory_pairs", "must be at least 1"});

  bool axes_ok = true;
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    const auto& u = c.geometry.axis[i];
    if (!u.allFinite() || std::abs(u.norm() - 1.0) > 1e-9) {
      errors.push_back({indexed("geometry.axis", i), "must be a unit vector (its norm is " + std::to_string(u.norm()) + ")"});
      axes_ok = false;
    }
    if (!is_rotation(c.geometry.mounting[i]))
      errors.push_back({indexed("geometry.mounting", i), "must be a proper rotation matrix (orthonormal, determinant +1)"});
  }

  // Beyond a few degrees the small-angle landing model no longer holds: a wrong unit, not a servo.
  if (!(std::isfinite(c.geometry.landing_sigma_rad) && c.geometry.landing_sigma_rad >= 0.0 &&
        c.geometry.landing_sigma_rad <= kMaxLandingSigmaRad))
    errors.push_back({"geometry.landing_sigma_rad", "must be in [0, 3°] (0 turns the landing estimates off)"});
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    const auto& measured = c.geometry.measured_landing_sigma_rad[i];
    if (measured && !(std::isfinite(*measured) && *measured >= 0.0 && *measured <= kMaxLandingSigmaRad))
      errors.push_back({"calibration." + indexed("servo", i) + ".landing_sigma_rad", "must be in [0, 3°]"});
  }

  const auto& s = c.schedule;
  if (!positive_finite(s.dwell_s)) errors.push_back({"schedule.dwell_s", "must be a positive time in s"});
  if (!positive_finite(s.transit_s)) errors.push_back({"schedule.transit_s", "must be a positive time in s"});
  if (!positive_finite(s.settle_s)) errors.push_back({"schedule.settle_s", "must be a positive time in s"});
  if (positive_finite(s.settle_s) && positive_finite(s.transit_s) && s.settle_s < s.transit_s)
    errors.push_back({"schedule.settle_s", "must be at least schedule.transit_s: a sensor cannot be settled while moving"});
  if (positive_finite(s.dwell_s) && positive_finite(s.settle_s) && s.dwell_s <= s.settle_s)
    errors.push_back({"schedule.dwell_s", "must be longer than schedule.settle_s, or no sample would ever update the filter"});
  if (!(std::isfinite(s.amplitude_rad) && s.amplitude_rad > 0.0 && s.amplitude_rad <= 3.14159265358979323846))
    errors.push_back({"schedule.amplitude_rad", "must be in (0, π]"});

  if (axes_ok && std::isfinite(s.amplitude_rad) && s.amplitude_rad > 0.0) {
    const int rank = observability_rank(c.geometry, s.amplitude_rad);
    if (rank < 6)
      errors.push_back({"geometry.axis2",
                        "with geometry.axis1 the biases are not observable (stacked H has rank " + std::to_string(rank) +
                            " of 6): the rotation axes must not be parallel"});
  }

  check_filter(c.gyro, "gyro", kGyroBounds, errors);
  check_filter(c.accel, "accel", kAccelBounds, errors);
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    const SensorCalibration& cal = c.sensor_calibration[i];
    const std::string sensor = "calibration." + indexed("sensor", i) + ".";
    // A real part is within a few per cent of nominal; anything far off is a wrong file or units.
    if (!plausible_scale_matrix(cal.accel_scale_misalignment))
      errors.push_back({sensor + "accel_scale_misalignment", "must be within 0.2 of the identity in every element"});
    if (!plausible_scale_matrix(cal.gyro_scale_misalignment))
      errors.push_back({sensor + "gyro_scale_misalignment", "must be within 0.2 of the identity in every element"});
    if (!cal.gyro_g_sensitivity.allFinite() || cal.gyro_g_sensitivity.cwiseAbs().maxCoeff() > 1e-2)
      errors.push_back({sensor + "gyro_g_sensitivity_s", "must be finite and below 0.01 s (5.6 °/s per g) in every element"});
    if (const auto& ends = c.geometry.endpoints[i]) {
      const std::string servo = "calibration." + indexed("servo", i) + ".";
      for (std::size_t end = 0; end < 2; ++end) {
        const std::string name = servo + (end == kMinusEnd ? "minus" : "plus");
        if (!is_rotation(ends->sensor_to_body[end])) {
          errors.push_back({name + "_sensor_to_body", "must be a proper rotation matrix (orthonormal, determinant +1)"});
        } else if (std::isfinite(ends->angle_rad[end]) && c.geometry.axis[i].allFinite()) {
          // A real end point is within a few degrees of the nominal one; far off means the file is
          // another unit's, or its ends are swapped.
          const Eigen::Matrix3d nominal =
              rotation_about<double>(c.geometry.axis[i], ends->angle_rad[end]) * c.geometry.mounting[i];
          const double cos_angle = std::clamp(((nominal.transpose() * ends->sensor_to_body[end]).trace() - 1.0) / 2.0, -1.0, 1.0);
          if (std::acos(cos_angle) > kMaxEndpointDeviationRad)
            errors.push_back({name + "_sensor_to_body",
                              "is more than 5° from geometry.axis/mounting at its angle: another unit's file, or minus "
                              "and plus swapped"});
        }
        if (!std::isfinite(ends->angle_rad[end]) || (end == kMinusEnd) != (ends->angle_rad[end] < 0.0))
          errors.push_back({name + "_angle_rad", "must be finite and on its own side of zero"});
      }
    }
  }
  return errors;
}

}  // namespace driftless::est

#include "oracle_fitted.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace driftless::bench {
namespace {

constexpr std::array<FittedTerm, 6> kTerms{{
    {"gyro_g_sensitivity", "the gyros' g-sensitivity G"},
    {"gyro_g_sensitivity_2yy", "sensor 2's G element yy alone (the one a level unit cannot observe in use)"},
    {"gyro_g_sensitivity_but_2yy", "every G element but sensor 2's yy"},
    {"gyro_scale_misalignment", "the gyros' scale factor and misalignment C_g"},
    {"accel_scale_misalignment", "the accelerometers' scale factor and misalignment C_a"},
    {"landings", "each move's landing: estimated with the firmware's landing states at the servos' true per-move "
                 "spread, fed the angle each servo lands at on average instead of where it landed"},
}};

}  // namespace

std::span<const FittedTerm> oracle_fitted_terms() { return kTerms; }

bool known_oracle_fitted_term(std::string_view key) {
  return std::any_of(kTerms.begin(), kTerms.end(), [key](const FittedTerm& t) { return t.key == key; });
}

bool oracle_estimates_landings(const std::vector<std::string>& terms) {
  return std::find(terms.begin(), terms.end(), "landings") != terms.end();
}

void take_landing_estimates(const std::array<double, est::kSensorCount>& repeatability_rad, est::EstimatorConfig& oracle) {
  for (std::size_t k = 0; k < est::kSensorCount; ++k) oracle.geometry.measured_landing_sigma_rad[k] = repeatability_rad[k] / std::sqrt(3.0);
  oracle.geometry.landing_sigma_rad = *oracle.geometry.measured_landing_sigma_rad[0];
}

void take_fitted_terms(const std::vector<std::string>& terms, const est::Calibration& fitted, est::EstimatorConfig& oracle) {
  for (std::size_t k = 0; k < est::kSensorCount; ++k) {
    const est::SensorCalibration& from = fitted.sensors[k];
    est::SensorCalibration& to = oracle.sensor_calibration[k];
    for (const std::string& term : terms) {
      if (term == "gyro_g_sensitivity") to.gyro_g_sensitivity = from.gyro_g_sensitivity;
      if (term == "gyro_g_sensitivity_2yy" && k == 1) to.gyro_g_sensitivity(1, 1) = from.gyro_g_sensitivity(1, 1);
      if (term == "gyro_g_sensitivity_but_2yy") {
        const double kept = to.gyro_g_sensitivity(1, 1);
        to.gyro_g_sensitivity = from.gyro_g_sensitivity;
        if (k == 1) to.gyro_g_sensitivity(1, 1) = kept;
      }
      if (term == "gyro_scale_misalignment") to.gyro_scale_misalignment = from.gyro_scale_misalignment;
      if (term == "accel_scale_misalignment") to.accel_scale_misalignment = from.accel_scale_misalignment;
    }
  }
}

}  // namespace driftless::bench

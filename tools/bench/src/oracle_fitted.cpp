#include "oracle_fitted.hpp"

#include <algorithm>
#include <array>

namespace driftless::bench {
namespace {

constexpr std::array<FittedTerm, 5> kTerms{{
    {"gyro_g_sensitivity", "the gyros' g-sensitivity G"},
    {"gyro_g_sensitivity_2yy", "sensor 2's G element yy alone (the one a level unit cannot observe in use)"},
    {"gyro_g_sensitivity_but_2yy", "every G element but sensor 2's yy"},
    {"gyro_scale_misalignment", "the gyros' scale factor and misalignment C_g"},
    {"accel_scale_misalignment", "the accelerometers' scale factor and misalignment C_a"},
}};

}  // namespace

std::span<const FittedTerm> oracle_fitted_terms() { return kTerms; }

bool known_oracle_fitted_term(std::string_view key) {
  return std::any_of(kTerms.begin(), kTerms.end(), [key](const FittedTerm& t) { return t.key == key; });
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

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numbers>

#include "driftless/calibrate/calibration_fit.hpp"

namespace driftless::cal {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kStandardGravity_mps2 = 9.80665;

void append(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));
void append(std::string& out, const char* format, ...) {
  char line[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  out += line;
}

// Scale factors (diagonal − 1) in ppm and misalignments (off-diagonal) in mrad, with ±σ.
void scale_block(std::string& out, const char* title, const Eigen::Matrix3d& m, const Eigen::Matrix3d& sigma) {
  append(out, "  %s\n    scale ppm     ", title);
  for (int a = 0; a < 3; ++a) append(out, " %c %+9.0f ±%5.0f", "xyz"[a], (m(a, a) - 1.0) * 1e6, sigma(a, a) * 1e6);
  append(out, "\n    misalign mrad ");
  constexpr int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (const auto& p : pairs) {
    append(out, " %c%c %+6.2f ±%4.2f", "xyz"[p[0]], "xyz"[p[1]], m(p[0], p[1]) * 1e3, sigma(p[0], p[1]) * 1e3);
  }
  if (!m.isApprox(m.transpose())) {
    append(out, "\n                  ");
    for (const auto& p : pairs) {
      append(out, " %c%c %+6.2f ±%4.2f", "xyz"[p[1]], "xyz"[p[0]], m(p[1], p[0]) * 1e3, sigma(p[1], p[0]) * 1e3);
    }
  }
  out += "\n";
}

}  // namespace

std::string format_fit_summary(const CalibrationFit& fit) {
  std::string out;
  const fw::CalibrationFile& f = fit.file;
  append(out, "calibration %s (latitude %.4f°, table rate %g °/s)\n", fw::format_calibration_id(f.calibration.id).c_str(),
         f.latitude_deg, f.table_rate_dps);
  for (std::size_t i = 0; i < 2; ++i) {
    const est::SensorCalibration& c = f.calibration.sensors[i];
    const fw::SensorCalibrationSigma& s = f.sigma[i];
    append(out, "sensor %zu\n", i + 1);
    scale_block(out, "accelerometer C_a (symmetric gauge)", c.accel_scale_misalignment, s.accel_scale_misalignment);
    scale_block(out, "gyro C_g", c.gyro_scale_misalignment, s.gyro_scale_misalignment);
    append(out, "  gyro g-sensitivity G, °/s per g (row: gyro axis, column: force axis)\n");
    const double to_dps_per_g = kDegPerRad * kStandardGravity_mps2;
    for (int r = 0; r < 3; ++r) {
      append(out, "    %c", "xyz"[r]);
      for (int col = 0; col < 3; ++col) {
        append(out, "  %+8.4f ±%6.4f", c.gyro_g_sensitivity(r, col) * to_dps_per_g, s.gyro_g_sensitivity(r, col) * to_dps_per_g);
      }
      out += "\n";
    }
    const auto& ends = *f.calibration.endpoints[i];
    for (std::size_t e = 0; e < 2; ++e) {
      const Eigen::Vector3d err = fit.report[i].end_error_rad[e] * kDegPerRad;
      const Eigen::Vector3d sd = f.endpoint_sigma[i].rotation_rad[e] * kDegPerRad;
      append(out, "  end %+7.2f° error about body x y z, deg: %+7.3f ±%5.3f  %+7.3f ±%5.3f  %+7.3f ±%5.3f\n",
             ends.angle_rad[e] * kDegPerRad, err.x(), sd.x(), err.y(), sd.y(), err.z(), sd.z());
    }
    const fw::CalibrationResiduals& r = f.residuals;
    append(out, "  residual RMS: accel rest %.1f µg, gyro rest %.2f °/h, gyro swing %.2f °/h (%d rest, %d swing windows)\n",
           r.accel_rest_rms_mps2[i] / kStandardGravity_mps2 * 1e6, r.gyro_rest_rms_radps[i] * kDegPerRad * 3600.0,
           r.gyro_swing_rms_radps[i] * kDegPerRad * 3600.0, r.rest_windows[i], r.swing_windows[i]);
    const SensorFitReport& rep = fit.report[i];
    append(out, "  scatter vs configured noise: accel ×%.2f, gyro ×%.2f; outlier windows dropped: %d accel, %d gyro\n",
           std::sqrt(rep.accel_variance_factor), std::sqrt(rep.gyro_variance_factor), rep.accel_rejected, rep.gyro_rejected);
    append(out, "  servo landing spread (one sigma per move): %.3f°\n", rep.landing_sigma_rad * kDegPerRad);
  }
  return out;
}

}  // namespace driftless::cal

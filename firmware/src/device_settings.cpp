#include "driftless/firmware/device_settings.hpp"

#include <cmath>

namespace driftless::fw {
namespace {

drv::GyroRange gyro_range(int dps) {
  switch (dps) {
    case 500: return drv::GyroRange::dps500;
    case 1000: return drv::GyroRange::dps1000;
    case 2000: return drv::GyroRange::dps2000;
    default: return drv::GyroRange::dps250;
  }
}

drv::AccelRange accel_range(int g) {
  switch (g) {
    case 4: return drv::AccelRange::g4;
    case 8: return drv::AccelRange::g8;
    case 16: return drv::AccelRange::g16;
    default: return drv::AccelRange::g2;
  }
}

std::uint32_t microseconds_to_ns(double us) { return static_cast<std::uint32_t>(std::lround(us * 1000.0)); }

}  // namespace

drv::Mpu6050Config mpu6050_settings(const UnitConfig& config, int sensor) {
  drv::Mpu6050Config c;
  c.address = config.imu.address[static_cast<std::size_t>(sensor)];
  c.gyro_range = gyro_range(config.imu.gyro_range_dps);
  c.accel_range = accel_range(config.imu.accel_range_g);
  c.dlpf = static_cast<drv::DigitalLowPass>(config.imu.dlpf_cfg);
  const double internal_hz = config.imu.dlpf_cfg == 0 ? 8000.0 : 1000.0;
  c.sample_rate_divider = static_cast<std::uint8_t>(std::lround(internal_hz / config.estimator.sample_rate_hz) - 1);
  c.mode = config.imu.read_mode == ImuReadMode::fifo ? drv::ReadMode::fifo : drv::ReadMode::data_ready;
  c.fifo_temperature = config.imu.fifo_temperature;
  return c;
}

drv::Pca9685Config pca9685_settings(const UnitConfig& config) {
  drv::Pca9685Config c;
  c.address = config.servo.pca9685_address;
  c.frequency_hz = 50.0;
  return c;
}

drv::ServoCalibration servo_settings(const UnitConfig& config, int servo) {
  const auto i = static_cast<std::size_t>(servo);
  const double amplitude = config.estimator.schedule.amplitude_rad;
  // The configured pulses are for the ±amplitude end points; the driver wants them at ±90°.
  const double minus = config.servo.pulse_at_minus_end_us[i];
  const double plus = config.servo.pulse_at_plus_end_us[i];
  const double per_rad = (plus - minus) / (2.0 * amplitude);
  const double centre = 0.5 * (plus + minus);
  drv::ServoCalibration c;
  c.pulse_at_minus90_ns = microseconds_to_ns(centre - per_rad * (3.14159265358979323846 / 2.0));
  c.pulse_at_plus90_ns = microseconds_to_ns(centre + per_rad * (3.14159265358979323846 / 2.0));
  c.min_angle_rad = -amplitude;
  c.max_angle_rad = amplitude;
  return c;
}

hal::TimeNs sample_period_ns(const UnitConfig& config) {
  return static_cast<hal::TimeNs>(std::llround(1e9 / config.estimator.sample_rate_hz));
}

}  // namespace driftless::fw

#include "driftless/sim_hal/calibration_truth.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "driftless/sim_hal/world.hpp"

namespace driftless::sim {

double true_settled_angle_rad(const World& world, int servo, double commanded_angle_rad) {
  const ServoModel& model = world.servo(servo);
  const double limit = model.config().travel_limit_rad;
  return std::clamp(commanded_angle_rad + model.endpoint_offset_rad(commanded_angle_rad), -limit, limit);
}

UnitCalibrationTruth calibration_truth(const World& world) {
  UnitCalibrationTruth truth;
  const bool errors_on = world.config().effects.sensor_errors;
  for (int i = 0; i < 2; ++i) {
    const auto index = static_cast<std::size_t>(i);
    SensorCalibrationTruth& s = truth.sensor[index];
    if (errors_on) {
      const SensorErrorParameters& p = world.error_parameters(i);
      s.accel_scale_misalignment = p.accel.scale_misalignment;
      s.gyro_scale_misalignment = p.gyro.scale_misalignment;
      s.g_sensitivity = p.g_sensitivity;
    }
    const SensorMount& mount = world.config().mounts[index];
    s.mounting = mount.mounting;
    s.servo_axis_b = mount.axis_b;
    const ServoConfig& servo = world.servo(i).config();
    s.commanded_angle_rad = {servo.angle_at_pulse_min_rad, servo.angle_at_pulse_max_rad};
    for (std::size_t end = 0; end < 2; ++end) {
      s.settled_angle_rad[end] = true_settled_angle_rad(world, i, s.commanded_angle_rad[end]);
      s.sensor_to_body_at_end[end] =
          Eigen::AngleAxisd(s.settled_angle_rad[end], mount.axis_b).toRotationMatrix() * mount.mounting;
    }
  }
  return truth;
}

}  // namespace driftless::sim

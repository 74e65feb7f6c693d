#include "driftless/sim_board/truth_recorder.hpp"

namespace driftless::simboard {
namespace {

run::Vec3 to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

run::TruthRow truth_row(const sim::TruthSample& truth, double unit_t_s, const FilterBiasTruth* filter_bias) {
  run::TruthRow row;
  row.t_s = unit_t_s;
  row.omega_radps = to_array(truth.omega_b_radps);
  row.force_mps2 = to_array(truth.specific_force_b_mps2);
  for (std::size_t k = 0; k < 2; ++k) {
    row.theta_rad[k] = truth.theta_rad[k];
    row.gyro_bias_radps[k] = to_array(truth.gyro_bias_radps[k]);
    row.accel_bias_mps2[k] = to_array(truth.accel_bias_mps2[k]);
    row.temp_c[k] = truth.temp_c[k];
  }
  if (filter_bias != nullptr) {
    if (const std::optional<FilterBias> b = filter_bias->at(truth)) {
      for (std::size_t k = 0; k < 2; ++k) {
        row.filter_gyro_bias_radps[k] = to_array(b->gyro[k]);
        row.filter_accel_bias_mps2[k] = to_array(b->accel[k]);
      }
    }
  }
  return row;
}

}  // namespace driftless::simboard

#pragma once
// The gyro signals the figures compare, in rad/s:
//   raw:       each sensor's own gyro in its frame S_i, with the true rate R_i(θ_i)ᵀω removed
//              when truth is known (the paper removes Earth rate too) and its turn-on bias removed,
//              as in Figure 4: the mean over the first turn_on_s of settled samples in each of its
//              servo's two positions. That is the sensor as a user without DriftLess has it, fixed
//              in the body and calibrated at turn-on: in one position its g-sensitivity times
//              gravity is a constant that calibration removes, whereas one turn-on mean for both
//              positions would leave the difference between them as a false drift. Only samples
//              where that sensor was settled are valid (a flip is not sensor error);
//   corrected: the combined output in B minus the true rate when truth is known.
#include <array>
#include <vector>

#include "driftless/estimator/geometry.hpp"
#include "run_data.hpp"

namespace driftless::report {

using AxisSeries = std::array<std::vector<double>, 3>;

struct RawGyroSeries {
  std::vector<double> t_s;
  std::array<std::vector<bool>, 2> valid;
  std::array<AxisSeries, 2> rate_radps;  // [sensor][axis][sample]
  // [sensor][servo position: 0 at a negative command, 1 at a positive one]
  std::array<std::array<run::Vec3, 2>, 2> turn_on_bias_radps{};
  double turn_on_s = 0.0;
};

struct CorrectedGyroSeries {
  std::vector<double> t_s;
  std::vector<bool> valid;
  AxisSeries rate_radps;
  AxisSeries accel_mps2;  // minus the true specific force when truth is known
  bool truth_removed = false;
  double converged_t_s = 0.0;  // before it the output still holds the turn-on biases
};

RawGyroSeries raw_gyro_series(const RunData& run, const est::Geometry& geometry, double turn_on_s);
CorrectedGyroSeries corrected_gyro_series(const RunData& run);

}  // namespace driftless::report

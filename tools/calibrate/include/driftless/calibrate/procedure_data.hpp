#pragma once
// The recordings cut into what the fit uses: window means of settled samples, each tagged with
// its orientation, its servo end and whether the table was at rest or swinging at constant rate.
// A recording that does not follow the procedure is refused with a ProcedureError naming the step.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "driftless/calibrate/procedure.hpp"
#include "driftless/calibrate/recording.hpp"
#include "driftless/estimator/estimator_config.hpp"

namespace driftless::cal {

class ProcedureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class WindowKind { rest, swing };

struct Window {
  int run = 0;          // which recording (biases restart with each)
  int orientation = 0;  // index into procedure_orientations()
  int sensor = 0;
  int end = 0;          // est::kMinusEnd / est::kPlusEnd
  int dwell = 0;        // which servo dwell (unique per run and sensor): its windows share one landing
  WindowKind kind = WindowKind::rest;
  double t_s = 0.0;     // mean sample time
  double command_rad = 0.0;
  double table_rate_radps = 0.0;   // signed, about the vertical (0 at rest)
  double table_angle_rad = 0.0;    // mean over the window (from the gyros, for the Earth rate)
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();   // means, in S_i
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
};

struct OrientationSegment {
  int run = 0;
  int orientation = 0;
  double start_s = 0.0;
  double end_s = 0.0;
};

struct ProcedureData {
  std::vector<Window> windows;
  std::vector<OrientationSegment> segments;
  std::array<std::array<double, 2>, est::kSensorCount> end_angle_rad{};  // median command per end
  double measured_rate_dps = 0.0;  // median swing rate through the nominal geometry
  int runs = 0;
  std::vector<std::string> warnings;
};

// Throws ProcedureError.
ProcedureData extract_procedure(const std::vector<Recording>& recordings, const est::EstimatorConfig& config,
                                const ProcedureSettings& settings);

}  // namespace driftless::cal

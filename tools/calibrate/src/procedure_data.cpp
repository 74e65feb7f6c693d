#include "driftless/calibrate/procedure_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <initializer_list>
#include <optional>
#include <string_view>

#include "driftless/estimator/geometry.hpp"
#include "settled_windows.hpp"

namespace driftless::cal {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Limits of the classification. Nominal de-rotation of an uncalibrated MPU6050 is good to a few
// degrees and a few percent, so the thresholds are wide in direction and magnitude and tight only
// in what the table itself controls: a constant rate within a window.
constexpr double kMinUpCosine = 0.95;           // the up axis within 18° of a body axis
// |f| within 20 % of g: a raw MPU6050 offset (up to ±80 mg, sensor-facts) flips sign with the
// servo and adds to a scale error of a few percent, so one end can read 10 % above g.
constexpr double kGravityMagnitudeTolerance = 0.2;
constexpr double kMaxAccelSpreadG = 0.05;       // the housing held still within a window
constexpr double kRestRateFraction = 0.02;      // rest: departure from the rest level below 2 % of the rate
constexpr double kSwingCandidateFraction = 0.3;  // a swing is at least 30 % of the expected rate ...
constexpr double kMaxOffVerticalFraction = 0.15;  // ... and about the vertical
constexpr double kRateRippleFraction = 0.005;   // rate ripple a constant-rate window may show

// Concatenation by append: GCC 12 reports a false -Wrestrict on "literal" + std::string chains
// (GCC bug 105329).
std::string join(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p);
  return out;
}

std::string format_double(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

double median(std::vector<double> v) {
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

Eigen::Vector3d median(const std::vector<Eigen::Vector3d>& v) {
  Eigen::Vector3d m;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> c;
    c.reserve(v.size());
    for (const Eigen::Vector3d& x : v) c.push_back(x(axis));
    m(axis) = median(std::move(c));
  }
  return m;
}

int end_of(double command_rad) { return command_rad >= 0.0 ? est::kPlusEnd : est::kMinusEnd; }

// Which orientation the housing is in, from one window's specific force through nominal geometry.
std::optional<int> orientation_of(const Eigen::Vector3d& force_b, double accel_spread, double gravity) {
  const double magnitude = force_b.norm();
  if (std::abs(magnitude - gravity) > kGravityMagnitudeTolerance * gravity) return std::nullopt;
  if (accel_spread > kMaxAccelSpreadG * gravity) return std::nullopt;
  const Eigen::Vector3d direction = force_b / magnitude;
  for (int k = 0; k < kOrientationCount; ++k) {
    if (direction.dot(up_in_body(k)) > kMinUpCosine) return k;
  }
  return std::nullopt;
}

struct Labelled {
  SettledWindow window;
  int orientation;
};

// Consecutive windows in one orientation, held long enough to be a step of the procedure.
std::vector<OrientationSegment> find_segments(std::vector<Labelled> labelled, int run, const ProcedureSettings& s) {
  std::sort(labelled.begin(), labelled.end(), [](const Labelled& a, const Labelled& b) { return a.window.t_s < b.window.t_s; });
  std::vector<OrientationSegment> segments;
  std::size_t k = 0;
  while (k < labelled.size()) {
    std::size_t j = k;
    while (j + 1 < labelled.size() && labelled[j + 1].orientation == labelled[k].orientation) ++j;
    const OrientationSegment seg{run, labelled[k].orientation, labelled[k].window.t_s - s.window_s,
                                 labelled[j].window.t_s + s.window_s};
    if (seg.end_s - seg.start_s >= s.min_segment_s) {
      if (!segments.empty() && segments.back().orientation == seg.orientation) {
        segments.back().end_s = seg.end_s;  // a brief misreading inside one step
      } else {
        segments.push_back(seg);
      }
    }
    k = j + 1;
  }
  return segments;
}

struct SegmentWindow {
  SettledWindow window;
  std::size_t segment;
  double departure_up = 0.0;   // rate about the vertical relative to the rest level (nominal geometry)
  double departure_off = 0.0;  // the rest of the departure
  bool constant = false;
  double table_angle = 0.0;
};

std::string orientation_name(int k) { return procedure_orientations()[static_cast<std::size_t>(k)].name; }

class Extractor {
 public:
  Extractor(const est::EstimatorConfig& config, const ProcedureSettings& settings)
      : config_(config), settings_(settings) {
    nominal_ = config.geometry;
    nominal_.endpoints = {};
    gravity_ = normal_gravity_mps2(settings.latitude_deg * std::numbers::pi / 180.0);
    rate_radps_ = settings.table_rate_dps * std::numbers::pi / 180.0;
  }

  ProcedureData run(const std::vector<Recording>& recordings) {
    ProcedureData data;
    data.runs = static_cast<int>(recordings.size());
    for (std::size_t r = 0; r < recordings.size(); ++r) add_recording(recordings[r], static_cast<int>(r), data);
    check_orientations(data);
    check_rate(data);
    classify(data);
    check_steps(data);
    end_angles(data);
    return data;
  }

 private:
  Eigen::Matrix3d nominal(int sensor, double command) const { return est::sensor_to_body<double>(nominal_, sensor, command); }

  void add_recording(const Recording& recording, int run, ProcedureData& data) {
    const SettledRecording settled = settled_windows(recording, config_.schedule.settle_s, settings_.window_s);
    if (settled.sample_interval_s > 0.0) sample_interval_s_ = settled.sample_interval_s;
    std::vector<Labelled> labelled;
    for (const SettledWindow& w : settled.windows) {
      const auto k = orientation_of(nominal(w.sensor, w.command_rad) * w.accel_mps2, w.accel_spread_mps2, gravity_);
      if (k) labelled.push_back({w, *k});
    }
    const std::vector<OrientationSegment> segments = find_segments(labelled, run, settings_);
    const std::size_t first_segment = data.segments.size();
    data.segments.insert(data.segments.end(), segments.begin(), segments.end());

    // Each window to its segment, then the rest level per segment, sensor and end.
    std::vector<SegmentWindow> in_run;
    for (const Labelled& l : labelled) {
      for (std::size_t s = 0; s < segments.size(); ++s) {
        if (segments[s].orientation == l.orientation && l.window.t_s >= segments[s].start_s &&
            l.window.t_s <= segments[s].end_s) {
          in_run.push_back({l.window, first_segment + s});
          break;
        }
      }
    }
    for (std::size_t s = 0; s < segments.size(); ++s) {
      std::array<std::array<Eigen::Vector3d, 2>, est::kSensorCount> level{};
      for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
        for (int end = 0; end < 2; ++end) {
          std::vector<Eigen::Vector3d> gyros;
          for (const SegmentWindow& w : in_run) {
            if (w.segment == first_segment + s && w.window.sensor == sensor && end_of(w.window.command_rad) == end) {
              gyros.push_back(w.window.gyro_radps);
            }
          }
          level[sensor][end] = gyros.empty() ? Eigen::Vector3d::Zero() : median(gyros);
        }
      }
      const Eigen::Vector3d up = up_in_body(segments[s].orientation);
      const std::vector<double> angle = table_angle(recording, settled, segments[s], level, up);
      for (SegmentWindow& w : in_run) {
        if (w.segment != first_segment + s) continue;
        const Eigen::Vector3d departure =
            nominal(w.window.sensor, w.window.command_rad) *
            (w.window.gyro_radps - level[w.window.sensor][end_of(w.window.command_rad)]);
        w.departure_up = up.dot(departure);
        w.departure_off = (departure - w.departure_up * up).norm();
        const double noise = config_.gyro.noise_density[w.window.sensor] / std::sqrt(sample_interval_s_);
        w.constant = w.window.gyro_spread_radps < 2.0 * noise + kRateRippleFraction * rate_radps_;
        double angle_sum = 0.0;
        for (std::size_t row = w.window.first_row; row <= w.window.last_row; ++row) angle_sum += angle[row];
        w.table_angle = angle_sum / static_cast<double>(w.window.last_row - w.window.first_row + 1);
      }
    }
    for (SegmentWindow& w : in_run) {
      pending_.push_back({w, run});
    }
  }

  // The table angle through a segment: the rate about the vertical integrated sample by sample
  // from the settled sensor (table at 0 when the segment starts at rest). Only the Earth rate
  // depends on it, so nominal geometry is accurate enough.
  std::vector<double> table_angle(const Recording& recording, const SettledRecording& settled, const OrientationSegment& seg,
                                  const std::array<std::array<Eigen::Vector3d, 2>, est::kSensorCount>& level,
                                  const Eigen::Vector3d& up) const {
    std::vector<double> angle(recording.rows.size(), 0.0);
    double psi = 0.0;
    double rate = 0.0;
    for (std::size_t k = 0; k < recording.rows.size(); ++k) {
      const run::RawRow& row = recording.rows[k];
      if (row.t_s < seg.start_s || row.t_s > seg.end_s) continue;
      if (k > 0 && recording.rows[k - 1].t_s >= seg.start_s) psi += rate * (row.t_s - recording.rows[k - 1].t_s);
      for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
        const auto i = static_cast<std::size_t>(sensor);
        const Eigen::Vector3d g(row.gyro_radps[i][0], row.gyro_radps[i][1], row.gyro_radps[i][2]);
        if (!settled.settled[k][i] || !g.allFinite()) continue;
        rate = up.dot(nominal(sensor, row.command_rad[i]) * (g - level[i][end_of(row.command_rad[i])]));
        break;
      }
      angle[k] = psi;
    }
    return angle;
  }

  void check_orientations(const ProcedureData& data) const {
    std::array<bool, kOrientationCount> found{};
    for (const OrientationSegment& s : data.segments) found[static_cast<std::size_t>(s.orientation)] = true;
    std::string found_list, missing_list;
    int missing = 0;
    for (int k = 0; k < kOrientationCount; ++k) {
      const Orientation& o = procedure_orientations()[static_cast<std::size_t>(k)];
      std::string& list = found[static_cast<std::size_t>(k)] ? found_list : missing_list;
      if (!list.empty()) list += ", ";
      list += found[static_cast<std::size_t>(k)] ? std::string(o.label) : join({"'", o.name, "'"});
      if (!found[static_cast<std::size_t>(k)]) ++missing;
    }
    if (missing == 0) return;
    throw ProcedureError(join({missing == 1 ? "orientation " : "orientations ", missing_list, " not found (found: ",
                               found_list.empty() ? "none" : found_list, ")"}));
  }

  bool swing_candidate(const SegmentWindow& w) const {
    return w.constant && std::abs(w.departure_up) > kSwingCandidateFraction * rate_radps_ &&
           w.departure_off < kMaxOffVerticalFraction * std::abs(w.departure_up);
  }

  void check_rate(ProcedureData& data) const {
    std::vector<double> rates;
    for (const auto& p : pending_) {
      if (swing_candidate(p.first)) rates.push_back(std::abs(p.first.departure_up));
    }
    if (rates.empty()) return;  // check_steps names the first orientation without swings
    data.measured_rate_dps = median(rates) * kDegPerRad;
    if (std::abs(data.measured_rate_dps / settings_.table_rate_dps - 1.0) > settings_.rate_tolerance) {
      throw ProcedureError(join({"swing rate ", format_double("%.1f", data.measured_rate_dps),
                                 " °/s does not match --table-rate-dps ", format_double("%g", settings_.table_rate_dps)}));
    }
  }

  void classify(ProcedureData& data) {
    for (std::size_t p = 0; p < pending_.size(); ++p) {
      const SegmentWindow& w = pending_[p].first;
      const OrientationSegment& seg = data.segments[w.segment];
      Window out;
      out.run = pending_[p].second;
      out.orientation = seg.orientation;
      out.sensor = w.window.sensor;
      out.end = end_of(w.window.command_rad);
      out.dwell = w.window.dwell;
      out.t_s = w.window.t_s;
      out.command_rad = w.window.command_rad;
      out.gyro_radps = w.window.gyro_radps;
      out.accel_mps2 = w.window.accel_mps2;
      out.table_angle_rad = w.table_angle;
      const double departure = std::hypot(w.departure_up, w.departure_off);
      if (w.constant && departure < kRestRateFraction * rate_radps_) {
        out.kind = WindowKind::rest;
      } else if (swing_candidate(w) &&
                 std::abs(std::abs(w.departure_up) / rate_radps_ - 1.0) < settings_.rate_tolerance) {
        out.kind = WindowKind::swing;
        out.table_rate_radps = std::copysign(rate_radps_, w.departure_up);
      } else {
        continue;  // turnaround, start or end of a swing
      }
      data.windows.push_back(out);
    }
  }

  void check_steps(const ProcedureData& data) const {
    const double amplitude_deg = config_.schedule.amplitude_rad * kDegPerRad;
    for (int k = 0; k < kOrientationCount; ++k) {
      std::array<std::array<int, 2>, est::kSensorCount> rest{};
      std::array<std::array<int, 2>, est::kSensorCount> swing{};  // [sensor][negative, positive]
      for (const Window& w : data.windows) {
        if (w.orientation != k) continue;
        if (w.kind == WindowKind::rest) ++rest[w.sensor][w.end];
        if (w.kind == WindowKind::swing) ++swing[w.sensor][w.table_rate_radps > 0.0 ? 1 : 0];
      }
      const std::string name = join({"'", orientation_name(k), "'"});
      double rest_s = 1e300;
      for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
        rest_s = std::min(rest_s, settings_.window_s * (rest[sensor][0] + rest[sensor][1]));
      }
      if (rest_s < settings_.min_rest_s) {
        throw ProcedureError(join({"rest in ", name, " too short: ", format_double("%.0f", rest_s), " s settled, need ≥ ",
                                   format_double("%g", settings_.min_rest_s), " s"}));
      }
      for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
        for (int end = 0; end < 2; ++end) {
          if (rest[sensor][end] > 0) continue;
          throw ProcedureError(join({"orientation ", name, ": servo ", std::to_string(sensor + 1), " never settled at ",
                                     format_double("%+.0f", end == est::kPlusEnd ? amplitude_deg : -amplitude_deg),
                                     "° at rest"}));
        }
      }
      for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
        if (swing[sensor][0] > 0 && swing[sensor][1] > 0) continue;
        throw ProcedureError(join({"orientation ", name, ": no constant-rate swings found (expected ±",
                                   format_double("%g", settings_.table_rate_dps), " °/s about the vertical)"}));
      }
    }
  }

  static void end_angles(ProcedureData& data) {
    for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
      for (int end = 0; end < 2; ++end) {
        std::vector<double> commands;
        for (const Window& w : data.windows) {
          if (w.sensor == sensor && w.end == end) commands.push_back(w.command_rad);
        }
        data.end_angle_rad[sensor][end] = median(std::move(commands));  // never empty after check_steps
      }
    }
  }

  const est::EstimatorConfig& config_;
  ProcedureSettings settings_;
  est::Geometry nominal_;
  double gravity_ = 0.0;
  double rate_radps_ = 0.0;
  double sample_interval_s_ = 0.005;
  std::vector<std::pair<SegmentWindow, int>> pending_;  // with their run
};

}  // namespace

ProcedureData extract_procedure(const std::vector<Recording>& recordings, const est::EstimatorConfig& config,
                                const ProcedureSettings& settings) {
  if (recordings.empty()) throw ProcedureError("no recordings");
  return Extractor(config, settings).run(recordings);
}

}  // namespace driftless::cal

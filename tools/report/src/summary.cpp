#include "summary.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "driftless/allan/sensor_kind.hpp"
#include "driftless/estimator/estimator.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "series.hpp"
#include "units.hpp"

namespace driftless::report {
namespace {

constexpr const char* kAxis[] = {"x", "y", "z"};

std::string fmt(const char* format, double value) {
  if (!std::isfinite(value)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string arw(const std::vector<GyroAllan>& set, const std::string& label) {
  for (const GyroAllan& g : set) {
    if (g.label != label) continue;
    if (!g.readout.angle_random_walk.value_si) return "– (" + g.readout.angle_random_walk.missing_reason + ")";
    return fmt("%.3f", *g.readout.angle_random_walk.value_si * allan::edge_units(allan::SensorKind::gyro).arw_per_si);
  }
  return "–";
}

// Whether the unit ran calibrated, and with which calibration: from its own DRIFTLESS_STATUS
// (status.csv), which the report's --calibration can only claim.
std::string unit_calibration(const RunData& run, const ReportCalibration& given) {
  if (run.status.empty()) {
    return "not known from this run folder (no status.csv: a run from driftless-replay or an older driftless-recv)";
  }
  std::vector<std::uint32_t> ids;
  for (const run::StatusRow& row : run.status) {
    if (ids.empty() || ids.back() != row.calibration_id) ids.push_back(row.calibration_id);
  }
  std::string text;
  for (const std::uint32_t id : ids) {
    if (!text.empty()) text += ", then ";
    text += id == 0 ? std::string("uncalibrated") : "calibrated, calibration " + fw::format_calibration_id(id);
  }
  text += " (the unit's DRIFTLESS_STATUS, " + std::to_string(run.status.size()) + " rows of status.csv)";
  if (ids.size() == 1 && given.id != 0 && ids.front() != given.id) {
    text += "; **not the calibration this report was given (" + fw::format_calibration_id(given.id) + ")**";
  }
  return text;
}

void overview(std::string& md, const RunData& run, const ReportCalibration& calibration) {
  std::size_t updated = 0;
  for (const auto& r : run.corrected) updated += (r.flags & est::output_flags::filter_updated) != 0 ? 1 : 0;
  md += "| | |\n|---|---|\n";
  md += "| duration | " + fmt("%.1f", run.t_end() - run.t_begin()) + " s (t = " + fmt("%.3f", run.t_begin()) + " … " +
        fmt("%.3f", run.t_end()) + " s) |\n";
  md += "| samples | " + std::to_string(run.corrected.size()) + " corrected, " + std::to_string(run.raw.size()) + " raw, " +
        std::to_string(run.bias.size()) + " bias rows |\n";
  md += "| filter updated on | " + fmt("%.1f", 100.0 * static_cast<double>(updated) / static_cast<double>(run.corrected.size())) +
        " % of samples (both sensors settled) |\n";
  md += "| truth | " + (run.truth_path ? run.truth_path->string() : std::string("none")) + " |\n";
  md += "| the unit ran | " + unit_calibration(run, calibration) + " |\n";
  md += "| raw gyros de-rotated with | " + calibration.description + " |\n\n";
}

void residuals(std::string& md, const RunData& run, const CorrectedGyroSeries& c) {
  const double from = run.t_begin() + 0.5 * (run.t_end() - run.t_begin());
  md += "## Residual bias of the corrected output\n\n";
  if (!c.truth_removed) {
    md += "No truth given, so the residual bias is not knowable: the corrected gyro's mean also holds Earth rate "
          "(up to 15 °/h) and any motion, the accelerometer's mean holds gravity. Shown instead: the plain mean of the "
          "corrected output over the second half of the run.\n\n";
  } else {
    md += "Mean of corrected output minus truth (gyro: minus true ω; accelerometer: minus true specific force) over the "
          "second half of the run (t ≥ " + fmt("%.1f", from) + " s; the first half lets the filter converge).\n\n";
  }
  md += "| axis | gyro [°/h] | accelerometer [mg] |\n|---|---:|---:|\n";
  for (std::size_t a = 0; a < 3; ++a) {
    const double g = mean_between(c.t_s, c.rate_radps[a], c.valid, from, run.t_end()) * kDegPerHourPerRadPerSecond;
    const double f = mean_between(c.t_s, c.accel_mps2[a], c.valid, from, run.t_end()) * kMilliGPerMps2;
    md += std::string("| ") + kAxis[a] + " | " + fmt("%+.2f", g) + " | " + fmt("%+.3f", f) + " |\n";
  }
  md += "\n";
  if (!c.truth_removed) return;
  // The bench's figure (docs/benchmarks.md): the RMS over windows of the window means, here over
  // the whole windows of the second half, and the norm of the per-axis RMS.
  constexpr double kWindowS = 100.0;
  const auto windows = static_cast<int>(std::floor((run.t_end() - from) / kWindowS));
  if (windows < 1) return;
  std::array<double, 3> gyro_ms{};
  std::array<double, 3> accel_ms{};
  for (int w = 0; w < windows; ++w) {
    const double begin = from + w * kWindowS;
    for (std::size_t a = 0; a < 3; ++a) {
      const double g = mean_between(c.t_s, c.rate_radps[a], c.valid, begin, begin + kWindowS) * kDegPerHourPerRadPerSecond;
      const double f = mean_between(c.t_s, c.accel_mps2[a], c.valid, begin, begin + kWindowS) * kMilliGPerMps2;
      gyro_ms[a] += g * g / windows;
      accel_ms[a] += f * f / windows;
    }
  }
  md += "In " + std::to_string(windows) + " whole " + fmt("%.0f", kWindowS) +
        " s windows from there (the bench's residual: RMS of the window means, and the norm of the three):\n\n";
  md += "| axis | gyro [°/h] | accelerometer [mg] |\n|---|---:|---:|\n";
  double gyro_norm = 0.0;
  double accel_norm = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    md += std::string("| ") + kAxis[a] + " | " + fmt("%.2f", std::sqrt(gyro_ms[a])) + " | " + fmt("%.3f", std::sqrt(accel_ms[a])) + " |\n";
    gyro_norm += gyro_ms[a];
    accel_norm += accel_ms[a];
  }
  md += "| norm | **" + fmt("%.2f", std::sqrt(gyro_norm)) + "** | **" + fmt("%.3f", std::sqrt(accel_norm)) + "** |\n\n";
}

void final_biases(std::string& md, const RunData& run) {
  md += "## Final bias estimates";
  md += run.has_truth() ? " vs truth\n\n" + run.bias_truth_description(true) + ".\n\n" : "\n\n(no truth given)\n\n";
  md += "| bias | estimate | ±1σ | truth | error | error / σ | unit |\n|---|---:|---:|---:|---:|---:|---|\n";
  const run::BiasRow& b = run.bias.back();
  const run::TruthRow* t = run.bias_truth_row(b.t_s);
  double worst_ratio = -1.0;
  std::string worst_name;
  for (int kind = 0; kind < 2; ++kind) {
    const bool gyro = kind == 0;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t a = 0; a < 3; ++a) {
        const double s = gyro ? kDegPerHourPerRadPerSecond : kMilliGPerMps2;
        const double est = (gyro ? b.gyro_bias_radps : b.accel_bias_mps2)[i][a] * s;
        const double sig = (gyro ? b.gyro_sigma_radps : b.accel_sigma_mps2)[i][a] * s;
        const double tru = t != nullptr ? RunData::bias_truth(*t, run.has_filter_truth(), gyro, i)[a] * s : std::nan("");
        const double ratio = sig > 0.0 ? std::abs(est - tru) / sig : std::nan("");
        const std::string name = std::string(gyro ? "gyro " : "accel ") + std::to_string(i + 1) + " " + kAxis[a];
        if (std::isfinite(ratio) && ratio > worst_ratio) worst_ratio = ratio, worst_name = name;
        const char* f = gyro ? "%+.2f" : "%+.3f";
        md += "| " + name + " | " + fmt(f, est) + " | " + fmt(gyro ? "%.2f" : "%.3f", sig) + " | " + fmt(f, tru) + " | " +
              fmt(f, est - tru) + " | " + fmt("%.1f", ratio) + " | " + (gyro ? "°/h" : "mg") + " |\n";
      }
    }
  }
  md += "\n(at t = " + fmt("%.3f", b.t_s) + " s, each sensor in its own frame";
  if (t != nullptr && std::abs(t->t_s - b.t_s) > 0.01) md += "; truth at t = " + fmt("%.3f", t->t_s) + " s, the last with both servos at an end";
  md += ")\n\n";
  if (worst_ratio >= 0.0) {
    md += "Largest |error| / σ: **" + fmt("%.1f", worst_ratio) + "** (" + worst_name + "). ";
    md += worst_ratio <= 3.0 ? "Every estimate is within 3σ of its truth.\n\n"
                             : "Beyond 3σ: the filter is not consistent with this truth (its σ is too small, or the truth is not what it estimates).\n\n";
  }
}

void noise(std::string& md, const AllanSet& allan) {
  md += "## Angle random walk (from the Allan deviation, °/√h)\n\n";
  md += "| axis | raw gyro 1 | raw gyro 2 | corrected |\n|---|---:|---:|---:|\n";
  for (std::size_t a = 0; a < 3; ++a) {
    const std::string x = kAxis[a];
    md += "| " + x + " | " + arw(allan.raw, "gyro 1 " + x) + " | " + arw(allan.raw, "gyro 2 " + x) + " | " +
          arw(allan.corrected, "corrected " + x) + " |\n";
  }
  md += "\nRaw: each sensor's settled samples only (flips cut out). Combining two sensors should lower the ARW by about √2.\n\n";
}

void coasting(std::string& md, const CoastResult& coast, bool truth) {
  md += "## Coasting on gyros alone (t = " + fmt("%.1f", coast.from_s) + " … " + fmt("%.1f", coast.to_s) + " s)\n\n";
  md += "| gyros | roll drift [°] | pitch drift [°] | equivalent bias [°/h] |\n|---|---:|---:|---:|\n";
  for (const AttitudeTrack& t : coast.tracks) {
    if (t.t_s.size() < 2) continue;
    const double roll = t.roll_error_rad.back() * kDegPerRad;
    const double pitch = t.pitch_error_rad.back() * kDegPerRad;
    const double elapsed_h = (t.t_s.back() - t.t_s.front()) / 3600.0;
    md += "| " + t.label + " | " + fmt("%+.4f", roll) + " | " + fmt("%+.4f", pitch) + " | " +
          fmt("%.2f", std::hypot(roll, pitch) / elapsed_h) + " |\n";
  }
  md += truth ? "\nDrift = attitude from the measured rate minus attitude from the true rate.\n\n"
              : "\nNo truth: the unit is taken as still, so Earth rate and any motion count as drift.\n\n";
}

}  // namespace

std::string summary_markdown(const RunData& run, const ReportCalibration& calibration, const CorrectedGyroSeries& corrected,
                             const AllanSet& allan, const CoastResult& coast, const std::vector<FigureOutcome>& figures) {
  std::string md = "# DriftLess run report: " + run.dir.string() + "\n\n";
  overview(md, run, calibration);
  residuals(md, run, corrected);
  final_biases(md, run);
  noise(md, allan);
  coasting(md, coast, run.has_truth());
  md += "## Figures\n\n";
  for (const FigureOutcome& f : figures) {
    md += "- `" + f.file + "`: " + f.description + (f.problem.empty() ? "" : " — **not drawn: " + f.problem + "**") + "\n";
  }
  if (!run.notes.empty()) {
    md += "\n## Notes\n\n";
    for (const auto& n : run.notes) md += "- " + n + "\n";
  }
  return md;
}

}  // namespace driftless::report

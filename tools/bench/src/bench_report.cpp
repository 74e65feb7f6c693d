#include "bench_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "driftless/allan/allan_deviation.hpp"
#include "driftless/allan/allan_plot.hpp"

namespace driftless::bench {
namespace {

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  return fmt::format("{:.{}f}", v, digits);
}

std::string time_text(const std::optional<double>& t) { return t ? fmt::format("{:.0f} s", *t) : "never"; }

std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "null"; }
std::string json_time(const std::optional<double>& t) { return t ? fmt::format("{:.1f}", *t) : "null"; }
std::string json_vec(const Eigen::Vector3d& v) {
  return fmt::format("[{}, {}, {}]", json_number(v.x()), json_number(v.y()), json_number(v.z()));
}

std::string case_title(const CaseSummary& c) {
  std::string t = fmt::format("{} — {}", c.scenario, c.preset);
  if (c.variant != "none") t += fmt::format(" — {}", c.variant);
  t += c.calibration == "fit" ? " — calibrated (driftless-calibrate fit)" : " — uncalibrated";
  return t;
}

void method_table(std::string& out, const CaseSummary& c) {
  const MethodSummary& oracle = c.methods[static_cast<std::size_t>(Method::oracle)];
  const MethodSummary& limit = c.methods[static_cast<std::size_t>(Method::oracle_true_motion)];
  out += "| method | gyro x | gyro y | gyro z | gyro ‖·‖ °/h | × oracle | accel x | accel y | accel z | accel ‖·‖ mg | × oracle | to < 10 °/h median / worst";
  out += c.fault_at_s ? " | after the step median / worst" : "";
  out += " | gyro × oracle, true motion | accel × oracle, true motion |\n";
  out += c.fault_at_s ? "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n" : "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < kMethodCount; ++m) {
    const MethodSummary& s = c.methods[m];
    if (!s.present) continue;
    out += fmt::format("| {} | {} | {} | {} | **{}** | {} | {} | {} | {} | **{}** | {} | {} / {}", kMethodNames[m],
                       num(s.gyro_dph.rms.x(), 2), num(s.gyro_dph.rms.y(), 2), num(s.gyro_dph.rms.z(), 2), num(s.gyro_dph.norm(), 2),
                       num(s.gyro_dph.norm() / oracle.gyro_dph.norm(), 2), num(s.accel_mg.rms.x(), 3), num(s.accel_mg.rms.y(), 3),
                       num(s.accel_mg.rms.z(), 3), num(s.accel_mg.norm(), 3), num(s.accel_mg.norm() / oracle.accel_mg.norm(), 2),
                       time_text(median_time(s.turn_on_s)), time_text(max_time(s.turn_on_s)));
    if (c.fault_at_s) out += fmt::format(" | {} / {}", time_text(median_time(s.recovery_s)), time_text(max_time(s.recovery_s)));
    out += fmt::format(" | {} | {} |\n", num(s.gyro_dph.norm() / limit.gyro_dph.norm(), 2), num(s.accel_mg.norm() / limit.accel_mg.norm(), 2));
  }
}

// The estimators over kLongWindowS windows: all units together, and the worst single unit.
void long_window_table(std::string& out, const CaseSummary& c) {
  const MethodSummary& ours = c.methods[static_cast<std::size_t>(Method::ours)];
  const MethodSummary& oracle = c.methods[static_cast<std::size_t>(Method::oracle)];
  if (!ours.present || !oracle.present || ours.unit_gyro_long_dph.empty()) return;
  const auto worst = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  out += fmt::format("\nThe same residuals in {:.0f} s windows ({} per unit); worst unit = the largest of the units' own "
                     "RMS norms.\n\n",
                     kLongWindowS, ours.gyro_long_dph.windows / ours.unit_gyro_long_dph.size());
  out += fmt::format("| method | gyro ‖·‖ °/h, {0:.0f} s | worst unit | accel ‖·‖ mg, {0:.0f} s | worst unit |\n", kLongWindowS);
  out += "|---|---|---|---|---|\n";
  for (const Method m : {Method::ours, Method::oracle, Method::oracle_true_motion}) {
    const MethodSummary& s = c.methods[static_cast<std::size_t>(m)];
    if (!s.present || s.unit_gyro_long_dph.empty()) continue;
    out += fmt::format("| {} | {} | {} | {} | {} |\n", kMethodNames[static_cast<std::size_t>(m)], num(s.gyro_long_dph.norm(), 2),
                       num(worst(s.unit_gyro_long_dph), 2), num(s.accel_long_mg.norm(), 3), num(worst(s.unit_accel_long_mg), 3));
  }
}

void bias_table(std::string& out, const CaseSummary& c) {
  out += "\n| estimator | sensor | gyro bias error x / y / z °/h | accel bias error x / y / z mg | NEES gyro | NEES accel |\n";
  out += "|---|---|---|---|---|---|\n";
  for (std::size_t e = 0; e < 2; ++e) {
    const BiasSummary& b = c.bias[e];
    for (std::size_t k = 0; k < 2; ++k) {
      out += fmt::format("| {} | {} | {} / {} / {} | {} / {} / {} | {} | {} |\n", e == 0 ? "driftless" : "oracle", k + 1,
                         num(b.gyro_dph[k].rms.x(), 2), num(b.gyro_dph[k].rms.y(), 2), num(b.gyro_dph[k].rms.z(), 2),
                         num(b.accel_mg[k].rms.x(), 3), num(b.accel_mg[k].rms.y(), 3), num(b.accel_mg[k].rms.z(), 3),
                         k == 0 ? num(b.nees_gyro, 2) : "", k == 0 ? num(b.nees_accel, 2) : "");
    }
  }
}

// Uncalibrated against calibrated, side by side, where both were run.
void calibration_table(std::string& out, std::span<const CaseSummary> cases) {
  std::string rows;
  for (const CaseSummary& fit : cases) {
    if (fit.calibration != "fit") continue;
    for (const CaseSummary& none : cases) {
      if (none.calibration != "none" || none.scenario != fit.scenario || none.preset != fit.preset || none.variant != fit.variant)
        continue;
      const auto& u = none.methods[static_cast<std::size_t>(Method::ours)];
      const auto& k = fit.methods[static_cast<std::size_t>(Method::ours)];
      const auto& o = fit.methods[static_cast<std::size_t>(Method::oracle)];
      rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", fit.scenario, fit.preset, num(u.gyro_dph.norm(), 2),
                          num(k.gyro_dph.norm(), 2), num(o.gyro_dph.norm(), 2), num(u.gyro_dph.norm() / k.gyro_dph.norm(), 1),
                          num(u.accel_mg.norm(), 3), num(k.accel_mg.norm(), 3), num(o.accel_mg.norm(), 3),
                          num(u.accel_mg.norm() / k.accel_mg.norm(), 1));
    }
  }
  if (rows.empty()) return;
  out += "\n### What the calibration removes\n\nThe combined output's residual norm, the same units and noise, uncalibrated "
         "and with the calibration driftless-calibrate fitted from a calibration-rig run of the same unit (other noise).\n\n"
         "| scenario | preset | gyro °/h uncalibrated | gyro °/h calibrated | oracle | × better | accel mg uncalibrated | "
         "accel mg calibrated | oracle | × better |\n|---|---|---|---|---|---|---|---|---|---|\n";
  out += rows;
}

}  // namespace

std::string markdown_report(const ReportHeader& h, std::span<const CaseSummary> cases) {
  std::string out;
  out += fmt::format("Made by `{}` (seeds {}, duration scale {}, {:.0f} s of wall time summed over the runs).\n\n", h.command, h.seeds,
                     h.duration_scale, h.total_wall_s);
  out += "Residual = RMS over 100 s windows (from the convergence time to the end) and seeds of the window-mean error of the "
         "output against the true body rate / specific force without the airframe vibration (zero-mean, so the mean of the "
         "continuous input has none of it, while its samples at the sample rate alias), per axis. Bias error = the same for each sensor's bias "
         "estimate against the bias that filter should hold in its own coordinates: the corrected noise-free measurement minus "
         "the de-rotated true input, on samples where both sensors are settled (uncalibrated: the true bias plus what scale, "
         "misalignment and end-point errors add at that end point; calibrated: the bias after the scale correction; with "
         "landing estimates (calibrated, geometry.landing_sigma_deg > 0), de-rotated with the true angles, since the filter holds each "
         "landing error apart from the biases). "
         "The oracle knows the true noise parameters, the true angle of every servo move and the unit's true calibration, and is fed "
         "the firmware's samples. The oracle with the true motion is the same estimator fed each chip's own errors (its reading "
         "less what the chip's filter made of the true input) on top of the true input at sensor 1's true sample instant without "
         "the airframe vibration: it knows when and what each chip sampled of the motion, which no firmware can, so it is the "
         "limit the sensors' own errors set. NEES = mean of eᵀP⁻¹e of the 6-state filter after convergence (6 if σ is "
         "honest). Time to < 10 °/h = the start of the first 100 s window (sliding in 10 s steps) after which every window's "
         "gyro residual norm stays below 10 °/h; for a scenario with a fault, measured up to the fault, and again from it.\n";
  if (!h.oracle_fitted.empty()) {
    out += fmt::format("\n**Oracle experiment (`--oracle-fitted {}`): in calibrated runs the oracle takes these terms from the unit's "
                       "fitted calibration instead of the truth, so it is no limit there.**\n",
                       h.oracle_fitted);
  }
  out += h.calibration_section;
  calibration_table(out, cases);
  for (const CaseSummary& c : cases) {
    out += fmt::format("\n### {}\n\n{:.0f} s per run, seeds {}, converged after {:.0f} s; {} dual samples, {} pairing drops, "
                       "max sample-truth offset {:.3f} ms; gyro gated {} (recoveries {}), accel gated {} (recoveries {}); "
                       "true-motion oracle: max stream-to-chip offset {:.3f} ms, {} samples without both chip samples.\n\n",
                       case_title(c), c.duration_s, c.seeds.size(), c.converged_after_s, c.pairs, c.pairing_drops,
                       c.max_truth_offset_ms, c.gyro_rejected, c.gyro_recoveries, c.accel_rejected, c.accel_recoveries,
                       c.max_chip_offset_ms, c.true_motion_unmatched);
    out += fmt::format("Bias-step alarms (output flag bias_step): {} {}", c.step_alarms_before_fault,
                       c.fault_at_s ? "before the fault" : "in all");
    if (c.fault_at_s) {
      const auto seconds = [](const std::optional<double>& t) { return t ? fmt::format("{:.2f} s", *t) : std::string("never"); };
      out += fmt::format(", {} from it; first after the fault median / worst {} / {}", c.step_alarms_after_fault,
                         seconds(median_time(c.step_alarm_delay_s)), seconds(max_time(c.step_alarm_delay_s)));
    }
    out += ".\n\n";
    method_table(out, c);
    long_window_table(out, c);
    bias_table(out, c);
  }
  bool any_variant = false;
  for (const CaseSummary& c : cases) any_variant = any_variant || c.variant != "none";
  if (any_variant) {
    out += "\n### Error sources, one switched off at a time\n\n| scenario | preset | switched off | driftless gyro ‖·‖ °/h | oracle "
           "gyro °/h | driftless accel ‖·‖ mg | oracle accel mg | NEES gyro | NEES accel | oracle, true motion gyro °/h | accel mg "
           "|\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const CaseSummary& c : cases) {
      const auto& ours = c.methods[static_cast<std::size_t>(Method::ours)];
      const auto& oracle = c.methods[static_cast<std::size_t>(Method::oracle)];
      const auto& limit = c.methods[static_cast<std::size_t>(Method::oracle_true_motion)];
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", c.scenario, c.preset, c.variant,
                         num(ours.gyro_dph.norm(), 2), num(oracle.gyro_dph.norm(), 2), num(ours.accel_mg.norm(), 3),
                         num(oracle.accel_mg.norm(), 3), num(c.bias[0].nees_gyro, 1), num(c.bias[0].nees_accel, 1),
                         num(limit.gyro_dph.norm(), 2), num(limit.accel_mg.norm(), 3));
    }
  }
  return out;
}

std::string json_report(const ReportHeader& h, std::span<const CaseSummary> cases) {
  std::string out = fmt::format("{{\n  \"command\": \"{}\",\n  \"seeds\": \"{}\",\n  \"duration_scale\": {},\n  \"oracle_fitted\": \"{}\",\n  \"cases\": [\n",
                                h.command, h.seeds, json_number(h.duration_scale), h.oracle_fitted);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseSummary& c = cases[i];
    out += fmt::format("    {{\"scenario\": \"{}\", \"preset\": \"{}\", \"variant\": \"{}\", \"calibration\": \"{}\", \"duration_s\": {}, \"seeds\": {}, "
                       "\"converged_after_s\": {}, \"fault_at_s\": {}, \"pairs\": {}, \"pairing_drops\": {}, "
                       "\"i2c_bytes_per_sample\": {{\"imu1\": {}, \"imu2\": {}, \"pwm\": {}}}, "
                       "\"i2c_transactions_per_sample\": {{\"imu1\": {}, \"imu2\": {}, \"pwm\": {}}},\n      \"methods\": {{",
                       c.scenario, c.preset, c.variant, c.calibration, json_number(c.duration_s), c.seeds.size(), json_number(c.converged_after_s),
                       json_time(c.fault_at_s), c.pairs, c.pairing_drops, json_number(c.i2c_bytes_per_sample[0]),
                       json_number(c.i2c_bytes_per_sample[1]), json_number(c.i2c_bytes_per_sample[2]),
                       json_number(c.i2c_transactions_per_sample[0]), json_number(c.i2c_transactions_per_sample[1]),
                       json_number(c.i2c_transactions_per_sample[2]));
    bool first = true;
    for (std::size_t m = 0; m < kMethodCount; ++m) {
      const MethodSummary& s = c.methods[m];
      if (!s.present) continue;
      std::string units_gyro, units_accel;
      for (std::size_t u = 0; u < s.unit_gyro_long_dph.size(); ++u) {
        if (u > 0) {
          units_gyro += ", ";
          units_accel += ", ";
        }
        units_gyro += json_number(s.unit_gyro_long_dph[u]);
        units_accel += json_number(s.unit_accel_long_mg[u]);
      }
      out += fmt::format("{}\n        \"{}\": {{\"gyro_residual_dph\": {}, \"accel_residual_mg\": {}, \"windows\": {}, "
                         "\"turn_on_median_s\": {}, \"turn_on_worst_s\": {}, \"recovery_median_s\": {}, "
                         "\"long_window_s\": {}, \"gyro_residual_long_dph\": {}, \"accel_residual_long_mg\": {}, "
                         "\"unit_gyro_residual_long_dph\": [{}], \"unit_accel_residual_long_mg\": [{}]}}",
                         first ? "" : ",", kMethodKeys[m], json_vec(s.gyro_dph.rms), json_vec(s.accel_mg.rms), s.gyro_dph.windows,
                         json_time(median_time(s.turn_on_s)), json_time(max_time(s.turn_on_s)), json_time(median_time(s.recovery_s)),
                         json_number(kLongWindowS), json_vec(s.gyro_long_dph.rms), json_vec(s.accel_long_mg.rms), units_gyro,
                         units_accel);
      first = false;
    }
    out += "},\n      \"bias\": {";
    for (std::size_t e = 0; e < 2; ++e) {
      const BiasSummary& b = c.bias[e];
      out += fmt::format("{}\n        \"{}\": {{\"gyro_error_dph\": [{}, {}], \"accel_error_mg\": [{}, {}], \"nees_gyro\": {}, "
                         "\"nees_accel\": {}}}",
                         e == 0 ? "" : ",", e == 0 ? "driftless" : "oracle", json_vec(b.gyro_dph[0].rms), json_vec(b.gyro_dph[1].rms),
                         json_vec(b.accel_mg[0].rms), json_vec(b.accel_mg[1].rms), json_number(b.nees_gyro), json_number(b.nees_accel));
    }
    out += fmt::format("}}}}{}\n", i + 1 < cases.size() ? "," : "");
  }
  out += "  ]\n}\n";
  return out;
}

namespace {

// Allan deviation of each axis, combined as the RMS over the axes.
std::vector<allan::AllanPoint> axis_rms_adev(const ErrorBins& bins, double from_s) {
  const std::vector<Eigen::Vector3d> means = bins.bin_means();
  const auto first = static_cast<std::size_t>(from_s / bins.bin_s());
  if (means.size() < first + 8) return {};
  std::vector<allan::AllanPoint> combined;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> series;
    for (std::size_t i = first; i < means.size(); ++i) series.push_back(means[i][axis]);
    const allan::AllanCurve curve = allan::overlapping_allan_deviation(series, bins.bin_s());
    if (combined.empty()) combined.resize(curve.points.size());
    for (std::size_t p = 0; p < curve.points.size() && p < combined.size(); ++p) {
      if (axis == 0) combined[p] = curve.points[p], combined[p].adev = combined[p].adev_lo = combined[p].adev_hi = 0.0;
      combined[p].adev += curve.points[p].adev * curve.points[p].adev / 3.0;
      combined[p].adev_lo += curve.points[p].adev_lo * curve.points[p].adev_lo / 3.0;
      combined[p].adev_hi += curve.points[p].adev_hi * curve.points[p].adev_hi / 3.0;
    }
  }
  for (auto& p : combined) {
    p.adev = std::sqrt(p.adev);
    p.adev_lo = std::sqrt(p.adev_lo);
    p.adev_hi = std::sqrt(p.adev_hi);
  }
  return combined;
}

}  // namespace

std::filesystem::path write_allan_plot(std::span<const RunResult> runs, const std::filesystem::path& dir, std::string& error) {
  std::vector<allan::PlotSeries> series;
  std::string name;
  // All gyro series first: the plot colours series by position, so each panel gets distinct colours.
  for (const bool gyro : {true, false}) {
    for (const RunResult& r : runs) {
      if (!r.spec.keep_allan_series) continue;
      name = fmt::format("allan-{}-{}{}", r.spec.scenario.name, r.spec.preset, r.spec.calibration_mode == "fit" ? "-calibrated" : "");
      for (std::size_t m = 0; m < kMethodCount; ++m) {
        const MethodTrace& t = r.methods[m];
        if (!t.present) continue;
        allan::PlotSeries s;
        s.label = fmt::format("{} (seed {})", kMethodNames[m], r.spec.seed);
        s.kind = gyro ? allan::SensorKind::gyro : allan::SensorKind::accel;
        s.points = axis_rms_adev(gyro ? t.gyro_fine : t.accel_fine, r.spec.converged_after_s);
        if (!s.points.empty()) series.push_back(std::move(s));
      }
    }
  }
  if (series.empty()) {
    error = "no run kept its residual series";
    return {};
  }
  const auto gnuplot = allan::find_on_path("gnuplot");
  if (!gnuplot) {
    error = "gnuplot is not on PATH";
    return {};
  }
  const std::filesystem::path script = dir / (name + ".gp");
  const std::filesystem::path png = dir / (name + ".png");
  {
    std::ofstream out(script);
    out << allan::allan_plot_script(series, png);
    if (!out) {
      error = "cannot write " + script.string();
      return {};
    }
  }
  if (allan::run_program(*gnuplot, {script.string()}) != 0) {
    error = "gnuplot failed on " + script.string();
    return {};
  }
  return png;
}

}  // namespace driftless::bench

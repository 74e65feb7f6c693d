#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "figures.hpp"
#include "gnuplot_script.hpp"
#include "series.hpp"
#include "units.hpp"

namespace driftless::report {
namespace {

constexpr const char* kAxis[] = {"x", "y", "z"};

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[k] * factor;
  return out;
}

}  // namespace

std::string figure_gyro_lowpass(const CorrectedGyroSeries& corrected, const RawGyroSeries& raw, double lowpass_s,
                                const std::filesystem::path& png) {
  const double step_s = lowpass_s / 4.0;
  const bool have_raw = !raw.t_s.empty();
  std::string script = script_head(png, have_raw ? 1800 : 1000, 700);
  char window[64];
  std::snprintf(window, sizeof window, "%.3g s moving average", lowpass_s);

  std::vector<std::vector<double>> corrected_columns;
  for (std::size_t a = 0; a < 3; ++a) {
    const Curve c = boxcar_lowpass(corrected.t_s, corrected.rate_radps[a], corrected.valid, lowpass_s, step_s);
    if (a == 0) corrected_columns.push_back(c.t_s);
    corrected_columns.push_back(scaled(c.value, kDegPerHourPerRadPerSecond));
  }
  if (corrected_columns.front().empty()) return "the run is shorter than the low-pass window (" + std::string(window) + ")";
  script += data_block("corrected", corrected_columns);
  if (have_raw) {
    std::vector<std::vector<double>> raw_columns;
    for (std::size_t u = 0; u < 2; ++u) {
      for (std::size_t a = 0; a < 3; ++a) {
        const Curve c = boxcar_lowpass(raw.t_s, raw.rate_radps[u][a], raw.valid[u], lowpass_s, step_s);
        if (raw_columns.empty()) raw_columns.push_back(c.t_s);
        raw_columns.push_back(scaled(c.value, kDegPerHourPerRadPerSecond));
      }
    }
    script += data_block("raw", raw_columns);
  }

  script += "set xlabel 'time  [s]'\nset ylabel 'angular rate  [°/h]'\nset key top left\n";
  if (have_raw) {
    script += "set multiplot layout 1,2\n";
    char title[256];
    std::snprintf(title, sizeof title,
                  "Raw gyros as if fixed in the body, %s\n(turn-on bias: mean of the first %g s in each servo position removed%s; flips cut out)", window,
                  raw.turn_on_s, corrected.truth_removed ? "; true rate removed" : "");
    script += "set title " + gnuplot_title(title) + "\nplot ";
    for (std::size_t u = 0; u < 2; ++u) {
      for (std::size_t a = 0; a < 3; ++a) {
        if (u + a > 0) script += ", \\\n     ";
        script += fmt::format("$raw using 1:{} with lines lw 2 lc rgb '{}' dt {} title 'gyro {} {}'", 2 + 3 * u + a,
                              kColours[3 * u + a], u == 0 ? "1" : "(6,4)", u + 1, kAxis[a]);
      }
    }
    script += "\n";
  }
  // The y range of the converged part: the turn-on biases before it are thousands of °/h.
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < corrected_columns[0].size(); ++k) {
    // A moving average still holds pre-convergence samples until its whole window is past it.
    if (corrected_columns[0][k] < corrected.converged_t_s + lowpass_s) continue;
    for (std::size_t a = 1; a <= 3; ++a) {
      if (!std::isfinite(corrected_columns[a][k])) continue;
      lo = std::min(lo, corrected_columns[a][k]);
      hi = std::max(hi, corrected_columns[a][k]);
    }
  }
  if (hi >= lo) {
    const double pad = std::max(0.15 * (hi - lo), 0.5);
    script += "set yrange [" + gnuplot_number(lo - pad) + ":" + gnuplot_number(hi + pad) + "]\n";
  }
  char converged[96];
  std::snprintf(converged, sizeof converged, "; filter converging before t = %.1f s (off scale)", corrected.converged_t_s);
  const std::string corrected_title = std::string("DriftLess corrected gyro (combined, body frame), ") + window +
                                      (corrected.truth_removed ? "\nminus the true rate (Earth rate and motion removed)"
                                                               : "\n(no truth: includes Earth rate and any motion)") +
                                      converged;
  script += "set title " + gnuplot_title(corrected_title) + "\nplot ";
  for (std::size_t a = 0; a < 3; ++a) {
    if (a > 0) script += ", \\\n     ";
    script += fmt::format("$corrected using 1:{} with lines lw 2 lc rgb '{}' title 'gyro {}'", 2 + a, kColours[a], kAxis[a]);
  }
  script += "\n";
  if (have_raw) script += "unset multiplot\n";
  return render(script, png);
}

}  // namespace driftless::report

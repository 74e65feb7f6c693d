#include <algorithm>
#include <cmath>

#include "figures.hpp"
#include "gnuplot_script.hpp"
#include "units.hpp"

namespace driftless::report {
namespace {

constexpr const char* kAxis[] = {"x", "y", "z"};

struct Panel {
  const char* title;
  bool gyro;
  std::size_t sensor;
};
constexpr Panel kPanels[] = {{"Gyro 1 bias", true, 0}, {"Gyro 2 bias", true, 1}, {"Accelerometer 1 bias", false, 0},
                             {"Accelerometer 2 bias", false, 1}};

double scale(bool gyro) { return gyro ? kDegPerHourPerRadPerSecond : kMilliGPerMps2; }
const char* unit(bool gyro) { return gyro ? "°/h" : "mg"; }

const run::Vec3& estimate(const run::BiasRow& r, const Panel& p) {
  return p.gyro ? r.gyro_bias_radps[p.sensor] : r.accel_bias_mps2[p.sensor];
}
const run::Vec3& sigma(const run::BiasRow& r, const Panel& p) {
  return p.gyro ? r.gyro_sigma_radps[p.sensor] : r.accel_sigma_mps2[p.sensor];
}

// The y range of the part after the filter converged: the prior σ at turn-on is so wide that it
// would flatten everything that follows.
struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  std::string text() const {
    const double pad = std::max(0.08 * (hi - lo), 1e-9 + 1e-3 * std::max(std::abs(hi), std::abs(lo)));
    std::string out = "[";
    return out.append(gnuplot_number(lo - pad)).append(":").append(gnuplot_number(hi + pad)).append("]");
  }
};

// error_mode: estimate minus truth with the band ±σ about zero; else estimate ±σ and the truth.
std::string bias_script(const RunData& run, const std::filesystem::path& png, bool error_mode) {
  std::string script = script_head(png, 1800, 1100);
  const double t_settled = run.converged_t_s();
  std::vector<std::string> plots;
  std::vector<std::string> ranges;
  for (std::size_t pi = 0; pi < 4; ++pi) {
    const Panel& p = kPanels[pi];
    // Columns: t, then per axis: value, band low, band high, truth.
    std::vector<std::vector<double>> columns(1 + 4 * 3);
    Range range;
    for (const run::BiasRow& r : run.bias) {
      columns[0].push_back(r.t_s);
      const run::TruthRow* t = run.bias_truth_row(r.t_s);
      for (std::size_t a = 0; a < 3; ++a) {
        const double est = estimate(r, p)[a] * scale(p.gyro);
        const double sig = sigma(r, p)[a] * scale(p.gyro);
        const double tru =
            t != nullptr ? RunData::bias_truth(*t, run.has_filter_truth(), p.gyro, p.sensor)[a] * scale(p.gyro) : std::nan("");
        const double value = error_mode ? est - tru : est;
        const double centre = error_mode ? 0.0 : est;
        columns[1 + 4 * a].push_back(value);
        columns[2 + 4 * a].push_back(centre - sig);
        columns[3 + 4 * a].push_back(centre + sig);
        columns[4 + 4 * a].push_back(error_mode ? std::nan("") : tru);
        if (r.t_s >= t_settled) {
          range.add(value);
          range.add(centre - sig);
          range.add(centre + sig);
          if (!error_mode) range.add(tru);
        }
      }
    }
    const std::string block = indexed_name("b", pi);
    script += data_block(block, columns);
    std::string plot;
    for (std::size_t a = 0; a < 3; ++a) {
      // gnuplot columns are 1-based: 1 is t, then value, band low, band high, truth per axis.
      const std::size_t value_column = 2 + 4 * a;
      const std::string colour = std::string("lc rgb '") + kColours[a] + "'";
      if (!plot.empty()) plot += ", \\\n     ";
      plot += "$" + block + " using 1:" + std::to_string(value_column + 1) + ":" + std::to_string(value_column + 2) +
              " with filledcurves fs transparent solid 0.18 noborder " + colour + " title '±1σ " + kAxis[a] + "'";
      plot += ", \\\n     $" + block + " using 1:" + std::to_string(value_column) + " with lines lw 2 " + colour + " title '" +
              (error_mode ? "error " : "estimate ") + kAxis[a] + "'";
      if (!error_mode && run.has_truth()) {
        plot += ", \\\n     $" + block + " using 1:" + std::to_string(value_column + 3) + " with lines lw 2 dt (6,4) " +
                colour + " title 'truth " + kAxis[a] + "'";
      }
    }
    plots.push_back(plot);
    ranges.push_back(range.text());
  }
  std::string title = error_mode ? "Bias estimate minus truth, with the filter's ±1σ band (each sensor's own frame)"
                                  : std::string("Bias estimates with ±1σ bands") +
                                        (run.has_truth() ? ", truth dashed" : " (no truth given)") + " (each sensor's own frame)";
  if (run.has_truth()) title.append("\n").append(run.bias_truth_description(false));
  script += "set multiplot layout 2,2 title " + gnuplot_title(title) + " font ',14'\n";
  script += "set xlabel 'time  [s]'\nset key outside right top\n";
  for (std::size_t pi = 0; pi < 4; ++pi) {
    const Panel& p = kPanels[pi];
    script += "set title " + gnuplot_string(p.title) + "\n";
    script += std::string("set ylabel ") + gnuplot_string(std::string(error_mode ? "estimate − truth" : "bias") + "  [" +
                                                          unit(p.gyro) + "]") + "\n";
    script += "set yrange " + ranges[pi] + "\nplot " + plots[pi] + "\n";
  }
  script += "unset multiplot\n";
  return script;
}

}  // namespace

std::string figure_bias_estimates(const RunData& run, const std::filesystem::path& png) {
  if (run.bias.size() < 2) return "bias.csv has fewer than 2 rows";
  return render(bias_script(run, png, false), png);
}

std::string figure_bias_error(const RunData& run, const std::filesystem::path& png) {
  if (!run.has_truth()) return "no truth: give --truth FILE.csv (the simulator's --truth output)";
  if (run.bias.size() < 2) return "bias.csv has fewer than 2 rows";
  return render(bias_script(run, png, true), png);
}

}  // namespace driftless::report

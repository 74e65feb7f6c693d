// driftless-allan: overlapping Allan deviation and IEEE 952 noise read-outs of recorded IMU
// columns. Exit status: 0 success, 1 bad input, 2 bad command line, 3 plot not produced.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "driftless/allan/allan_plot.hpp"
#include "driftless/allan/allan_report.hpp"
#include "driftless/allan/sample_interval.hpp"
#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/csv/csv_reader.hpp"

namespace {

using namespace driftless;
namespace fs = std::filesystem;

constexpr const char* kProgram = "driftless-allan";
constexpr int kExitNoPlot = cli::kBadOutput;

struct Settings {
  std::vector<std::string> files;
  std::vector<std::string> columns;
  std::string out_dir = ".";
  std::string time_column = "t_s";
  double rate_hz = 0.0;
  std::optional<double> from_s;  // only rows with time >= from_s
  int points_per_decade = 10;
  std::string kind;
  std::vector<std::string> scales;
  double confidence = allan::kOneSigmaConfidence;
  double spacing_tolerance = 0.05;
  bool no_plot = false;
};

// Input error that already names its place (file, column); printed as is.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double parse_scale(const std::string& token) {
  if (token == "deg") return std::numbers::pi / 180.0;
  if (token == "g") return allan::kStandardGravity_mps2;
  if (token == "mg") return allan::kStandardGravity_mps2 * 1e-3;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc{} || end != token.data() + token.size() || !(value != 0.0) || !std::isfinite(value)) {
    throw InputError("--scale: '" + token + "' is not a non-zero number, 'deg', 'g' or 'mg'");
  }
  return value;
}

std::vector<std::string> series_labels(const Settings& settings) {
  std::set<std::string> names;
  for (const auto& file : settings.files) names.insert(fs::path(file).filename().string());
  const bool names_unique = names.size() == settings.files.size();
  std::vector<std::string> prefixes;
  for (const auto& file : settings.files) {
    if (settings.files.size() == 1) {
      prefixes.emplace_back();
    } else {
      prefixes.push_back((names_unique ? fs::path(file).filename().string() : file) + ":");
    }
  }
  return prefixes;
}

double sample_interval_s(const Settings& settings, const std::string& file, const csv::NumericColumns& table) {
  if (settings.rate_hz > 0.0) return 1.0 / settings.rate_hz;
  const allan::SampleSpacing spacing =
      allan::analyse_sample_spacing(table.column(settings.time_column), settings.spacing_tolerance);
  if (spacing.irregular > spacing.intervals / 100 || spacing.non_increasing > 0) {
    std::fprintf(stderr,
                 "driftless-allan: warning: %s: irregular sample spacing: %.1f %% of %zu intervals differ from the "
                 "median %.6g s by more than %.0f %% (shortest %.3g s, longest %.3g s, %zu not increasing); the "
                 "analysis assumes uniform samples at %.6g Hz: pass --rate HZ if the sensor sampled uniformly\n",
                 file.c_str(), 100.0 * spacing.irregular_fraction(), spacing.intervals, spacing.median_s,
                 100.0 * settings.spacing_tolerance, spacing.min_s, spacing.max_s, spacing.non_increasing,
                 1.0 / spacing.median_s);
  }
  return spacing.median_s;
}

// The rows of `table` whose time is at least `from_s`, every column cut alike. A filter's start-up
// (the first seconds of corrected.csv) would otherwise dominate the long averaging times.
csv::NumericColumns rows_from(const csv::NumericColumns& table, const std::string& time_column, double from_s,
                              const std::string& file) {
  const std::vector<double>& t = table.column(time_column);
  std::vector<std::size_t> kept;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t[r] >= from_s) kept.push_back(r);
  }
  if (kept.empty()) {
    double last = t.front();
    for (double v : t) last = std::max(last, v);
    std::ostringstream message;
    message << file << ": no row has " << time_column << " >= " << from_s << " (--from-s); the latest is " << last << " s";
    throw InputError(message.str());
  }
  csv::NumericColumns out;
  out.names = table.names;
  out.values.resize(table.values.size());
  for (std::size_t c = 0; c < table.values.size(); ++c) {
    out.values[c].reserve(kept.size());
    for (std::size_t r : kept) out.values[c].push_back(table.values[c][r]);
  }
  return out;
}

std::vector<allan::ColumnAnalysis> analyse(const Settings& settings) {
  std::vector<double> scales;
  for (const auto& token : settings.scales) scales.push_back(parse_scale(token));
  if (scales.size() > 1 && scales.size() != settings.columns.size()) {
    throw InputError("--scale: give one factor for all columns or one per column (" +
                     std::to_string(settings.columns.size()) + "), not " + std::to_string(scales.size()));
  }
  std::optional<allan::SensorKind> forced_kind;
  if (!settings.kind.empty()) forced_kind = allan::parse_sensor_kind(settings.kind);

  allan::AllanOptions options;
  options.points_per_decade = settings.points_per_decade;
  options.confidence = settings.confidence;
  const auto prefixes = series_labels(settings);

  std::vector<allan::ColumnAnalysis> results;
  for (std::size_t f = 0; f < settings.files.size(); ++f) {
    const std::string& file = settings.files[f];
    std::vector<std::string> wanted = settings.columns;
    if (settings.rate_hz <= 0.0 || settings.from_s) {
      csv::CsvReader probe(file);
      if (!probe.find_column(settings.time_column)) {
        throw InputError(file + ":1: no '" + settings.time_column + "' column to " +
                         (settings.from_s ? "select rows by --from-s" : "take the sample interval from: pass --rate HZ"));
      }
      if (std::find(wanted.begin(), wanted.end(), settings.time_column) == wanted.end()) {
        wanted.push_back(settings.time_column);
      }
    }
    csv::NumericColumns table = csv::read_numeric_columns(file, wanted);
    if (table.torn_tail) std::fprintf(stderr, "driftless-allan: warning: %s\n", table.torn_tail->c_str());
    if (table.kept_unterminated_last_row)
      std::fprintf(stderr,
                   "driftless-allan: warning: %s: the last row has no line break; it is used, but if the file's writer "
                   "was cut off its last number may be short\n",
                   file.c_str());
    if (settings.from_s) table = rows_from(table, settings.time_column, *settings.from_s, file);
    double tau0_s = 0.0;
    try {
      tau0_s = sample_interval_s(settings, file, table);
    } catch (const std::invalid_argument& e) {
      throw InputError(file + ": column '" + settings.time_column + "': " + e.what());
    }
    for (std::size_t c = 0; c < settings.columns.size(); ++c) {
      const std::string& name = settings.columns[c];
      allan::ColumnAnalysis result;
      result.label = prefixes[f] + name;
      const auto kind = forced_kind ? forced_kind : allan::sensor_kind_from_column(name);
      if (!kind) {
        throw InputError(file + ": column '" + name +
                         "': cannot tell from its name whether it is a gyro (gyro*, omega*, g?_*) or an accelerometer "
                         "(acc*, a?_*, f_*): pass --kind gyro|accel");
      }
      result.kind = *kind;
      std::vector<double> samples = table.column(name);
      const double scale = scales.empty() ? 1.0 : scales[scales.size() == 1 ? 0 : c];
      for (double& value : samples) value *= scale;
      if (samples.size() < 4) {
        throw InputError(file + ": column '" + name + "': " + std::to_string(samples.size()) +
                         " samples are too few for an Allan deviation (at least 4)");
      }
      try {
        result.curve = allan::overlapping_allan_deviation(samples, tau0_s, options);
      } catch (const std::invalid_argument& e) {
        throw InputError(file + ": column '" + name + "': " + e.what());
      }
      result.readout = allan::read_noise_terms(result.curve);
      results.push_back(std::move(result));
    }
  }
  return results;
}

int draw_plot(const Settings& settings, const std::vector<allan::ColumnAnalysis>& results) {
  const fs::path png = fs::path(settings.out_dir) / "allan.png";
  const auto gnuplot = allan::find_on_path("gnuplot");
  if (!gnuplot) {
    std::fprintf(stderr,
                 "driftless-allan: error: gnuplot is not installed (not found on PATH), so %s was not drawn; the CSV "
                 "files are written. Install it (Debian: apt-get install gnuplot-nox) or pass --no-plot.\n",
                 png.c_str());
    return kExitNoPlot;
  }
  std::vector<allan::PlotSeries> series;
  for (const auto& r : results) series.push_back({r.label, r.kind, r.curve.points, r.readout.angle_random_walk.value_si});
  const fs::path script_path = fs::path(settings.out_dir) / "allan.gp";
  {
    std::ofstream script(script_path);
    script << allan::allan_plot_script(series, png);
    if (!script) {
      std::fprintf(stderr, "driftless-allan: error: %s: cannot write the gnuplot script\n", script_path.c_str());
      return kExitNoPlot;
    }
  }
  const int status = allan::run_program(*gnuplot, {script_path.string()});
  if (status != 0) {
    std::fprintf(stderr, "driftless-allan: error: gnuplot failed (status %d) on %s; the CSV files are written\n", status,
                 script_path.c_str());
    return kExitNoPlot;
  }
  std::printf("wrote %s\n", png.c_str());
  return 0;
}

int run(const Settings& settings) {
  std::set<std::string> seen;
  for (const auto& column : settings.columns) {
    if (!seen.insert(column).second) throw InputError("--columns names '" + column + "' twice");
  }
  const auto results = analyse(settings);
  std::error_code ec;
  fs::create_directories(settings.out_dir, ec);
  if (ec) throw InputError(settings.out_dir + ": cannot create the output folder: " + ec.message());
  const fs::path dir(settings.out_dir);
  allan::write_allan_csv(dir / "allan.csv", results);
  allan::write_noise_csv(dir / "noise.csv", results);
  std::printf("%s", allan::noise_table_text(results).c_str());
  std::printf("wrote %s and %s\n", (dir / "allan.csv").c_str(), (dir / "noise.csv").c_str());
  if (settings.no_plot) return 0;
  return draw_plot(settings, results);
}

void describe_command_line(CLI::App& app, Settings& settings) {
  app.add_option("files", settings.files, "CSV files with a header row; several files are labelled file:column")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--columns", settings.columns, "columns to analyse, comma separated (rates in rad/s or m/s², or see --scale)")
      ->required()
      ->delimiter(',');
  app.add_option("--out", settings.out_dir, "output folder (created if missing)")->capture_default_str();
  app.add_option("--rate", settings.rate_hz, "sample rate in Hz (default: median spacing of the time column)")
      ->default_str("")
      ->check(cli::positive_number());
  app.add_option("--time-column", settings.time_column, "time-stamp column in seconds")->capture_default_str();
  app.add_option("--from-s", settings.from_s,
                 "analyse only the rows whose time column is at least S seconds (skip the filter's start-up)")
      ->check(cli::non_negative_number());
  app.add_option("--points-per-decade", settings.points_per_decade, "tau grid density")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--kind", settings.kind, "sensor kind of all columns, instead of guessing it from the names")
      ->check(CLI::IsMember({"gyro", "accel"}));
  app.add_option("--scale", settings.scales,
                 "factor(s) to SI applied to the samples: one for all columns or one per column; a number, 'deg' "
                 "(°/s to rad/s), 'g' or 'mg' (to m/s²)")
      ->delimiter(',');
  app.add_option("--confidence", settings.confidence, "two-sided confidence level of adev_lo..adev_hi")
      ->check(cli::number_between(0.01, 0.999))
      ->capture_default_str();
  app.add_option("--spacing-tolerance", settings.spacing_tolerance,
                 "relative deviation from the median time step counted as irregular")
      ->check(cli::number_between(0.0, 10.0))
      ->capture_default_str();
  app.add_flag("--no-plot", settings.no_plot, "write the CSV files only (no gnuplot needed)");
  app.footer(
      "Example:\n"
      "  driftless-allan run1/corrected.csv --columns gyro_x,gyro_y,gyro_z --from-s 60 --out allan_out\n"
      "  driftless-allan run1/corrected.csv run2/corrected.csv --columns gyro_z --from-s 60 --out compare\n"
      "  driftless-allan mpu.csv --columns gyro_x_dps,acc_x_g --scale deg,g --rate 99.317\n"
      "Exit status: 0 success, 1 bad input, 2 bad command line, 3 plot not produced (CSVs written).");
}

// CsvError and InputError name file, line and column.
int run_or_stop(const Settings& settings) {
  try {
    return run(settings);
  } catch (const std::exception& e) {
    throw cli::Stop{cli::kBadInput, std::string("error: ") + e.what()};
  }
}

}  // namespace

constexpr const char* kDescription =
    "Overlapping Allan deviation of recorded IMU columns, with IEEE Std 952 read-outs (angle random "
    "walk, bias instability, rate random walk), written as allan.csv, noise.csv and allan.png.";

int main(int argc, char** argv) {
  return cli::run_main<Settings>(kProgram, kDescription, argc, argv, describe_command_line, run_or_stop);
}

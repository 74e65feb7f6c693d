// driftless-report: figures and a summary of a run folder, in the spirit of the DriftLess paper's
// Figures 4, 5 and 10. Exit status: 0 success, 1 bad input, 2 bad command line, 3 a figure or
// the summary could not be produced.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "coast.hpp"
#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/cli/unit_config_step.hpp"
#include "driftless/csv/csv_error.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/config_file.hpp"
#include "figures.hpp"
#include "gyro_series.hpp"
#include "run_data.hpp"
#include "summary.hpp"

namespace {

using namespace driftless;
namespace fs = std::filesystem;

constexpr const char* kProgram = "driftless-report";

struct Settings {
  std::string run_dir;
  std::string truth;
  std::string out_dir;
  std::string config_file;
  std::string calibration_file;
  std::optional<double> coast_start_s;
  std::optional<double> coast_s;
  std::optional<double> lowpass_s;
  double turn_on_s = 10.0;
};

void describe_command_line(CLI::App& app, Settings& s) {
  app.add_option("RUN_DIR", s.run_dir, "run folder written by driftless-recv or driftless-replay")->required();
  app.add_option("--truth", s.truth, "the simulator's truth CSV (default: RUN_DIR/truth.csv when present)");
  app.add_option("--out", s.out_dir, "folder for the PNGs, their gnuplot scripts and summary.md (default: RUN_DIR)");
  app.add_option("--config", s.config_file, "the unit's configuration file, for its geometry (default: built-in)");
  app.add_option("--calibration", s.calibration_file,
                 "the unit's calibration file: the raw gyros are de-rotated with its measured end points "
                 "(default: the one --config names, else the nominal geometry)");
  app.add_option("--coast-start", s.coast_start_s, "start of the coasting window, s (default: the middle of the run)");
  app.add_option("--coast-s", s.coast_s, "length of the coasting window, s (default: to the end of the run)")
      ->check(cli::positive_number());
  app.add_option("--lowpass-s", s.lowpass_s, "moving-average window of the low-pass figure, s (default: run/30, 1..100 s)")
      ->check(cli::positive_number());
  app.add_option("--turn-on-s", s.turn_on_s, "raw gyros: the turn-on bias is their mean over this first stretch, s")
      ->check(cli::positive_number())
      ->capture_default_str();
  app.footer(
      "Example:\n"
      "  driftless --scenario thermal --duration 600 --uncalibrated --serial none --record sim.tlog --truth truth.csv\n"
      "  driftless-recv sim.tlog --out run1\n"
      "  driftless-report run1 --truth truth.csv --coast-start 300 --coast-s 240\n"
      "Writes gyro_lowpass.png (paper Fig. 4), allan.png (Fig. 5), bias_estimates.png, bias_error.png (with truth),\n"
      "coast_attitude.png (Fig. 10) and summary.md into --out.");
}

// The unit's geometry for the raw-gyro panels: --config (or the built-in one) with the calibration
// it names or --calibration. Only those panels need it, so a run is still reported without one.
fw::UnitConfig geometry_config(const Settings& s, report::ReportCalibration& given) {
  fw::UnitConfig config = cli::unit_config_or_stop(kProgram, s.config_file);
  const bool no_calibration_named = s.calibration_file.empty() && config.calibration.file.empty();
  const fw::CalibrationChoice calibration = fw::choose_calibration(config, s.calibration_file, no_calibration_named);
  for (const std::string& e : calibration.errors) cli::report(kProgram, e);
  if (!calibration.ok) throw cli::Stop{cli::kBadCommandLine, ""};
  std::printf("driftless-report: raw gyros de-rotated with the geometry of: %s\n", calibration.description.c_str());
  given = {calibration.description, config.estimator.calibration_id};
  return config;
}

report::RunData load_run(const Settings& s) {
  try {
    return report::load_run(s.run_dir, s.truth.empty() ? std::nullopt : std::optional<fs::path>(s.truth));
  } catch (const std::runtime_error& e) {
    throw cli::Stop{cli::kBadInput, e.what()};
  }
}

struct Windows {
  double coast_start_s = 0.0;
  double coast_s = 0.0;
  double lowpass_s = 0.0;
};

Windows choose_windows(const Settings& s, const report::RunData& run) {
  const double duration = run.t_end() - run.t_begin();
  Windows w;
  w.coast_start_s = s.coast_start_s.value_or(run.t_begin() + 0.5 * duration);
  w.coast_s = s.coast_s.value_or(std::max(0.0, run.t_end() - w.coast_start_s));
  if (!(w.coast_start_s >= run.t_begin() && w.coast_start_s < run.t_end())) {  // NaN is outside too
    throw cli::Stop{cli::kBadCommandLine, fmt::format("--coast-start {:g} s is outside the run (t = {:g} .. {:g} s)", w.coast_start_s,
                                                      run.t_begin(), run.t_end())};
  }
  w.lowpass_s = s.lowpass_s.value_or(std::clamp(duration / 30.0, 1.0, 100.0));
  return w;
}

fs::path create_output_folder(const Settings& s) {
  const fs::path out_dir = s.out_dir.empty() ? fs::path(s.run_dir) : fs::path(s.out_dir);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw cli::Stop{cli::kBadOutput, out_dir.string() + ": cannot create the output folder: " + ec.message()};
  return out_dir;
}

// What the figures and the summary show: the corrected and raw gyro series, their Allan
// deviations and the coast.
struct Analysis {
  report::CorrectedGyroSeries corrected;
  report::RawGyroSeries raw;
  report::AllanSet allan;
  report::CoastResult coast;
};

Analysis analyse(const report::RunData& run, const est::Geometry& geometry, const Settings& s, const Windows& w) {
  Analysis a;
  a.corrected = report::corrected_gyro_series(run);
  a.raw = report::raw_gyro_series(run, geometry, s.turn_on_s);
  a.allan = report::gyro_allan(a.corrected, a.raw);
  a.coast = report::coast(run, a.corrected, a.raw, w.coast_start_s, w.coast_s);
  return a;
}

std::vector<report::FigureOutcome> draw_figures(const report::RunData& run, const Analysis& a, const Windows& w,
                                                const fs::path& out_dir) {
  const report::CorrectedGyroSeries& corrected = a.corrected;
  const report::RawGyroSeries& raw = a.raw;
  const report::AllanSet& allan = a.allan;
  const report::CoastResult& coast = a.coast;
  std::vector<report::FigureOutcome> figures;
  const auto draw = [&](const std::string& file, const std::string& description, auto&& make) {
    figures.push_back({file, description, make(out_dir / file)});
  };
  draw("gyro_lowpass.png", "low-pass filtered raw gyros vs corrected gyro, °/h (paper Fig. 4)",
       [&](const fs::path& png) { return report::figure_gyro_lowpass(corrected, raw, w.lowpass_s, png); });
  draw("allan.png", "Allan deviation of the raw gyros vs the corrected gyro (paper Fig. 5)",
       [&](const fs::path& png) { return report::figure_allan(allan, corrected.converged_t_s, png); });
  draw("bias_estimates.png", "bias estimates with ±1σ bands" + std::string(run.has_truth() ? " and truth" : ""),
       [&](const fs::path& png) { return report::figure_bias_estimates(run, png); });
  if (run.has_truth()) {
    draw("bias_error.png", "bias estimate minus truth with ±1σ bands",
         [&](const fs::path& png) { return report::figure_bias_error(run, png); });
  }
  draw("coast_attitude.png", "roll/pitch drift coasting on gyros alone (paper Fig. 10)",
       [&](const fs::path& png) { return report::figure_coast(coast, png); });
  return figures;
}

int write_summary(const report::RunData& run, const report::ReportCalibration& calibration, const Analysis& a,
                  const std::vector<report::FigureOutcome>& figures, const fs::path& out_dir) {
  const std::string md = report::summary_markdown(run, calibration, a.corrected, a.allan, a.coast, figures);
  const fs::path summary_path = out_dir / "summary.md";
  {
    std::ofstream out(summary_path);
    out << md;
    if (!out) throw cli::Stop{cli::kBadOutput, summary_path.string() + ": cannot write"};
  }
  std::printf("%s\nwritten: %s and the figures in %s\n", md.c_str(), summary_path.string().c_str(), out_dir.string().c_str());
  bool all_drawn = true;
  for (const auto& f : figures) {
    if (f.problem.empty()) continue;
    cli::report(kProgram, f.file + " not drawn: " + f.problem);
    all_drawn = false;
  }
  return all_drawn ? cli::kSuccess : cli::kBadOutput;
}

int report_run(const Settings& s) {
  report::ReportCalibration calibration;
  const fw::UnitConfig config = geometry_config(s, calibration);
  const report::RunData run = load_run(s);
  const Windows windows = choose_windows(s, run);
  const fs::path out_dir = create_output_folder(s);
  const Analysis analysis = analyse(run, config.estimator.geometry, s, windows);
  const std::vector<report::FigureOutcome> figures = draw_figures(run, analysis, windows, out_dir);
  return write_summary(run, calibration, analysis, figures, out_dir);
}

}  // namespace

constexpr const char* kDescription =
    "Figures and a summary table of a driftless run folder (corrected.csv, bias.csv, raw.csv).";

int main(int argc, char** argv) {
  return cli::run_main<Settings>(kProgram, kDescription, argc, argv, describe_command_line, report_run);
}

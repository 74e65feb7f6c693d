// driftless-report: figures and a summary of a run folder, in the spirit of the DriftLess paper's
// Figures 4, 5 and 10. Exit status: 0 success, 1 bad input, 2 bad command line, 3 a figure or
// the summary could not be produced.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include "coast.hpp"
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

constexpr int kExitBadInput = 1;
constexpr int kExitBadUsage = 2;
constexpr int kExitNoOutput = 3;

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Figures and a summary table of a driftless run folder (corrected.csv, bias.csv, raw.csv)."};
  Settings s;
  app.add_option("RUN_DIR", s.run_dir, "run folder written by driftless-recv or driftless-replay")->required();
  app.add_option("--truth", s.truth, "the simulator's truth CSV (default: RUN_DIR/truth.csv when present)");
  app.add_option("--out", s.out_dir, "folder for the PNGs, their gnuplot scripts and summary.md (default: RUN_DIR)");
  app.add_option("--config", s.config_file, "the unit's configuration file, for its geometry (default: built-in)");
  app.add_option("--calibration", s.calibration_file,
                 "the unit's calibration file: the raw gyros are de-rotated with its measured end points "
                 "(default: the one --config names, else the nominal geometry)");
  app.add_option("--coast-start", s.coast_start_s, "start of the coasting window, s (default: the middle of the run)");
  app.add_option("--coast-s", s.coast_s, "length of the coasting window, s (default: to the end of the run)")
      ->check(CLI::PositiveNumber);
  app.add_option("--lowpass-s", s.lowpass_s, "moving-average window of the low-pass figure, s (default: run/30, 1..100 s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--turn-on-s", s.turn_on_s, "raw gyros: the turn-on bias is their mean over this first stretch, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.footer(
      "Example:\n"
      "  driftless --scenario thermal --duration 600 --serial none --record sim.tlog --truth truth.csv\n"
      "  driftless-recv sim.tlog --out run1\n"
      "  driftless-report run1 --truth truth.csv --coast-start 300 --coast-s 240\n"
      "Writes gyro_lowpass.png (paper Fig. 4), allan.png (Fig. 5), bias_estimates.png, bias_error.png (with truth),\n"
      "coast_attitude.png (Fig. 10) and summary.md into --out.");
  CLI11_PARSE(app, argc, argv);

  fw::UnitConfig config;
  if (!s.config_file.empty()) {
    const fw::ConfigLoad load = fw::load_config_file(s.config_file);
    for (const auto& issue : load.issues) std::fprintf(stderr, "driftless-report: %s\n", fw::format_issue(issue).c_str());
    if (!load.config) return kExitBadUsage;
    config = *load.config;
  }
  // Only the raw-gyro panels need it, so a run is still reported without a calibration.
  const bool no_calibration_named = s.calibration_file.empty() && config.calibration.file.empty();
  const fw::CalibrationChoice calibration = fw::choose_calibration(config, s.calibration_file, no_calibration_named);
  for (const std::string& e : calibration.errors) std::fprintf(stderr, "driftless-report: %s\n", e.c_str());
  if (!calibration.ok) return kExitBadUsage;
  std::printf("driftless-report: raw gyros de-rotated with the geometry of: %s\n", calibration.description.c_str());
  const est::Geometry& geometry = config.estimator.geometry;

  report::RunData run;
  try {
    run = report::load_run(s.run_dir, s.truth.empty() ? std::nullopt : std::optional<fs::path>(s.truth));
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "driftless-report: %s\n", e.what());
    return kExitBadInput;
  }
  const double duration = run.t_end() - run.t_begin();
  const double coast_start = s.coast_start_s.value_or(run.t_begin() + 0.5 * duration);
  const double coast_length = s.coast_s.value_or(std::max(0.0, run.t_end() - coast_start));
  if (coast_start < run.t_begin() || coast_start >= run.t_end()) {
    std::fprintf(stderr, "driftless-report: --coast-start %g s is outside the run (t = %g .. %g s)\n", coast_start,
                 run.t_begin(), run.t_end());
    return kExitBadUsage;
  }
  const double lowpass_s = s.lowpass_s.value_or(std::clamp(duration / 30.0, 1.0, 100.0));

  const fs::path out_dir = s.out_dir.empty() ? fs::path(s.run_dir) : fs::path(s.out_dir);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "driftless-report: %s: cannot create the output folder: %s\n", out_dir.string().c_str(), ec.message().c_str());
    return kExitNoOutput;
  }

  const report::CorrectedGyroSeries corrected = report::corrected_gyro_series(run);
  const report::RawGyroSeries raw = report::raw_gyro_series(run, geometry, s.turn_on_s);
  const report::AllanSet allan = report::gyro_allan(corrected, raw);
  const report::CoastResult coast = report::coast(run, corrected, raw, coast_start, coast_length);

  std::vector<report::FigureOutcome> figures;
  const auto draw = [&](const std::string& file, const std::string& description, auto&& make) {
    figures.push_back({file, description, make(out_dir / file)});
  };
  draw("gyro_lowpass.png", "low-pass filtered raw gyros vs corrected gyro, °/h (paper Fig. 4)",
       [&](const fs::path& png) { return report::figure_gyro_lowpass(corrected, raw, lowpass_s, png); });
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

  const std::string md = report::summary_markdown(run, corrected, allan, coast, figures);
  const fs::path summary_path = out_dir / "summary.md";
  {
    std::ofstream out(summary_path);
    out << md;
    if (!out) {
      std::fprintf(stderr, "driftless-report: %s: cannot write\n", summary_path.string().c_str());
      return kExitNoOutput;
    }
  }
  std::printf("%s\nwritten: %s and the figures in %s\n", md.c_str(), summary_path.string().c_str(), out_dir.string().c_str());
  bool all_drawn = true;
  for (const auto& f : figures) {
    if (f.problem.empty()) continue;
    std::fprintf(stderr, "driftless-report: %s not drawn: %s\n", f.file.c_str(), f.problem.c_str());
    all_drawn = false;
  }
  return all_drawn ? 0 : kExitNoOutput;
}

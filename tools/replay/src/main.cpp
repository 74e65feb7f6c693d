// driftless-replay: run the firmware's estimator offline on recorded raw samples and write
// corrected.csv and bias.csv, bit-identical to what the unit computed from the same samples.
// Exit status: 0 success, 1 bad input, 2 bad command line, 3 output could not be written.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "driftless/csv/csv_error.hpp"
#include "driftless/estimator/estimator_config.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/config_file.hpp"
#include "replay_inputs.hpp"
#include "replay_run.hpp"

namespace {

using namespace driftless;
namespace fs = std::filesystem;

constexpr int kExitBadInput = 1;
constexpr int kExitBadUsage = 2;
constexpr int kExitBadOutput = 3;

struct Settings {
  std::string input;
  std::string config_file;
  std::string calibration_file;
  bool uncalibrated = false;
  std::optional<double> settle_s;
  std::optional<int> bias_every;
  std::string out_dir = "replay";
  bool skip_bad_rows = false;
};

// The unit's configuration: the file the firmware used, or the firmware's built-in defaults.
std::optional<fw::UnitConfig> load_config(const Settings& s) {
  fw::ConfigLoad load;
  if (s.config_file.empty()) {
    load.config = fw::UnitConfig{};
    load.issues = fw::validate_unit_config(*load.config, "built-in defaults");
  } else {
    load = fw::load_config_file(s.config_file);
  }
  for (const auto& issue : load.issues) std::fprintf(stderr, "driftless-replay: %s\n", fw::format_issue(issue).c_str());
  if (!load.issues.empty() || !load.config) return std::nullopt;
  return load.config;
}

int bias_decimation(const fw::UnitConfig& config) {
  return std::max(1, static_cast<int>(std::lround(config.estimator.sample_rate_hz / config.link.bias_rate_hz)));
}

void print_vector(const char* label, const Eigen::Vector3d& v, double scale, const char* unit) {
  std::printf("  %-22s %+12.3f %+12.3f %+12.3f  %s\n", label, v.x() * scale, v.y() * scale, v.z() * scale, unit);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Replay recorded raw samples through the unit's estimator, offline."};
  Settings s;
  app.add_option("INPUT", s.input, "a tlog holding DRIFTLESS_RAW_SAMPLE messages, or a raw.csv table")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--config", s.config_file, "the unit's configuration file (the one the firmware used)");
  app.add_option("--calibration", s.calibration_file, "the calibration file the firmware ran with (overrides [calibration] file)");
  app.add_flag("--uncalibrated", s.uncalibrated, "replay without a calibration, as a firmware run with --uncalibrated");
  app.add_option("--settle-s", s.settle_s,
                 "override schedule.settle_s: a sensor counts as settled once its command is unchanged this long");
  app.add_option("--bias-every", s.bias_every, "write a bias row every N samples (default: the firmware's rate)")
      ->check(CLI::PositiveNumber);
  app.add_option("--out", s.out_dir, "folder for corrected.csv and bias.csv (and raw.csv from a tlog)")
      ->capture_default_str();
  app.add_flag("--skip-bad-rows", s.skip_bad_rows, "CSV input: skip and count bad rows instead of stopping at the first");
  app.footer(
      "Examples:\n"
      "  driftless-replay run1/stream.tlog --config unit.toml --calibration cal.toml --out run1-replay\n"
      "  driftless-replay run1/raw.csv --uncalibrated --settle-s 1.5 --out settle-1.5\n"
      "raw.csv columns: t_s,cmd1,cmd2,g1_x,g1_y,g1_z,a1_x,a1_y,a1_z,g2_x,g2_y,g2_z,a2_x,a2_y,a2_z,temp1,temp2\n"
      "(rad, rad/s, m/s^2 in each sensor's frame, degC).");
  CLI11_PARSE(app, argc, argv);

  std::optional<fw::UnitConfig> config = load_config(s);
  if (!config) return kExitBadUsage;
  const fw::CalibrationChoice calibration = fw::choose_calibration(*config, s.calibration_file, s.uncalibrated);
  for (const std::string& e : calibration.errors) std::fprintf(stderr, "driftless-replay: %s\n", e.c_str());
  if (!calibration.ok) return kExitBadUsage;
  std::printf("driftless-replay: %s\n", calibration.description.c_str());
  if (s.settle_s) {
    config->estimator.schedule.settle_s = *s.settle_s;
    bool bad = false;
    for (const est::ConfigError& e : est::validate(config->estimator)) {
      std::fprintf(stderr, "driftless-replay: --settle-s %g: %s: %s\n", *s.settle_s, e.field.c_str(), e.message.c_str());
      bad = true;
    }
    if (bad) return kExitBadUsage;
  }
  const int bias_every = s.bias_every.value_or(bias_decimation(*config));

  std::error_code ec;
  fs::create_directories(s.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "driftless-replay: %s: cannot create the output folder: %s\n", s.out_dir.c_str(), ec.message().c_str());
    return kExitBadOutput;
  }

  const replay::InputKind kind = replay::detect_input_kind(s.input);
  std::optional<replay::ReplayRun> replay_run;
  replay::InputReport report;
  try {
    replay_run.emplace(config->estimator, bias_every, s.out_dir, kind == replay::InputKind::recording);
  } catch (const csv::CsvError& e) {
    std::fprintf(stderr, "driftless-replay: %s\n", e.what());
    return kExitBadOutput;
  }
  const auto on_sample = [&replay_run](const run::RawRow& row, std::uint64_t index) { replay_run->step(row, index); };
  try {
    report = kind == replay::InputKind::csv ? replay::read_csv_samples(s.input, s.skip_bad_rows, on_sample)
                                            : replay::read_recording_samples(s.input, on_sample);
  } catch (const std::runtime_error& e) {
    // Input errors name their file, line and column. (Write failures surface at finish().)
    std::fprintf(stderr, "driftless-replay: %s\n", e.what());
    return kExitBadInput;
  }
  try {
    replay_run->finish();
  } catch (const csv::CsvError& e) {
    std::fprintf(stderr, "driftless-replay: %s\n", e.what());
    return kExitBadOutput;
  }

  for (const auto& w : report.warnings) std::fprintf(stderr, "driftless-replay: warning: %s\n", w.c_str());
  if (report.unit_calibration_id && *report.unit_calibration_id != config->estimator.calibration_id) {
    // A deliberate comparison is a legitimate use, so this warns rather than stops.
    std::fprintf(stderr,
                 "driftless-replay: warning: the unit ran with calibration %s, this replay with %s: the output is not "
                 "the unit's (pass the calibration file it ran with for a bit-identical replay)\n",
                 *report.unit_calibration_id == 0 ? "none" : fw::format_calibration_id(*report.unit_calibration_id).c_str(),
                 config->estimator.calibration_id == 0 ? "none" : fw::format_calibration_id(config->estimator.calibration_id).c_str());
  }
  if (report.skipped.count > 0) {
    std::fprintf(stderr, "driftless-replay: skipped %zu bad rows (--skip-bad-rows):\n", report.skipped.count);
    for (const auto& m : report.skipped.first_messages) std::fprintf(stderr, "  %s\n", m.c_str());
    if (report.skipped.count > report.skipped.first_messages.size()) std::fprintf(stderr, "  ...\n");
  }
  if (report.missing_samples > 0) {
    std::fprintf(stderr,
                 "driftless-replay: warning: %llu raw samples are missing from the recording (first gap at t = %.6f s); "
                 "from there on the replay is not the unit's computation\n",
                 static_cast<unsigned long long>(report.missing_samples), report.first_gap_t_s.value_or(0.0));
  }
  if (replay_run->samples() == 0) {
    std::fprintf(stderr, "driftless-replay: %s: no raw samples (DRIFTLESS_RAW_SAMPLE messages or CSV rows)\n", s.input.c_str());
    return kExitBadInput;
  }

  const auto& estimator = replay_run->estimator();
  constexpr double kDegPerHour = 180.0 / 3.14159265358979323846 * 3600.0;
  constexpr double kMilliG = 1000.0 / 9.80665;
  std::printf("driftless-replay: %s: %llu samples, t = %.3f .. %.3f s, settle_s %g, bias row every %d samples\n",
              s.input.c_str(), static_cast<unsigned long long>(replay_run->samples()), replay_run->first_t_s().value_or(0.0),
              replay_run->last_t_s(), config->estimator.schedule.settle_s, bias_every);
  std::printf("final bias estimates (each in its sensor's frame):\n");
  print_vector("gyro 1", estimator.gyro_filter().bias(0), kDegPerHour, "deg/h");
  print_vector("gyro 2", estimator.gyro_filter().bias(1), kDegPerHour, "deg/h");
  print_vector("accel 1", estimator.accel_filter().bias(0), kMilliG, "mg");
  print_vector("accel 2", estimator.accel_filter().bias(1), kMilliG, "mg");
  std::printf("written:\n  %s (%llu rows)\n  %s (%zu rows)\n", (fs::path(s.out_dir) / run::kCorrectedFile).string().c_str(),
              static_cast<unsigned long long>(replay_run->samples()), (fs::path(s.out_dir) / run::kBiasFile).string().c_str(),
              replay_run->bias_rows());
  if (kind == replay::InputKind::recording) {
    std::printf("  %s (%llu rows)\n", (fs::path(s.out_dir) / run::kRawFile).string().c_str(),
                static_cast<unsigned long long>(replay_run->samples()));
  }
  return 0;
}

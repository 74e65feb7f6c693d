// driftless-replay: run the firmware's estimator offline on recorded raw samples and write
// corrected.csv and bias.csv, bit-identical to what the unit computed from the same samples.
// Exit status: 0 success, 1 bad input, 2 bad command line, 3 output could not be written.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/cli/unit_config_step.hpp"
#include "driftless/csv/csv_error.hpp"
#include "driftless/estimator/estimator_config.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/config_file.hpp"
#include "replay_inputs.hpp"
#include "replay_run.hpp"

namespace {

using namespace driftless;
namespace fs = std::filesystem;

constexpr const char* kProgram = "driftless-replay";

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

void print_vector(const char* label, const Eigen::Vector3<fw::EstimatorScalar>& estimate, double scale, const char* unit) {
  const Eigen::Vector3d v = estimate.cast<double>();
  std::printf("  %-22s %+12.3f %+12.3f %+12.3f  %s\n", label, v.x() * scale, v.y() * scale, v.z() * scale, unit);
}

void describe_command_line(CLI::App& app, Settings& s) {
  app.add_option("INPUT", s.input, "a tlog holding DRIFTLESS_RAW_SAMPLE messages, or a raw.csv table")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--config", s.config_file, "the unit's configuration file (the one the firmware used)");
  app.add_option("--calibration", s.calibration_file, "the calibration file the firmware ran with (overrides [calibration] file)");
  app.add_flag("--uncalibrated", s.uncalibrated, "replay without a calibration, as a firmware run with --uncalibrated");
  app.add_option("--settle-s", s.settle_s,
                 "override schedule.settle_s: a sensor counts as settled once its command is unchanged this long");
  app.add_option("--bias-every", s.bias_every, "write a bias row every N samples (default: the firmware's rate)")
      ->check(cli::positive_number());
  app.add_option("--out", s.out_dir, "folder for corrected.csv and bias.csv (and raw.csv from a tlog)")
      ->capture_default_str();
  app.add_flag("--skip-bad-rows", s.skip_bad_rows, "CSV input: skip and count bad rows instead of stopping at the first");
  app.footer(
      "Examples:\n"
      "  driftless-replay run1/stream.tlog --config unit.toml --calibration cal.toml --out run1-replay\n"
      "  driftless-replay run1/raw.csv --uncalibrated --settle-s 1.5 --out settle-1.5\n"
      "raw.csv columns: t_s,cmd1,cmd2,g1_x,g1_y,g1_z,a1_x,a1_y,a1_z,g2_x,g2_y,g2_z,a2_x,a2_y,a2_z,temp1,temp2\n"
      "(rad, rad/s, m/s^2 in each sensor's frame, degC).");
}

// The unit's configuration (the file the firmware used, or its built-in defaults), the
// calibration it ran with and the command line's --settle-s.
fw::UnitConfig replay_config(const Settings& s) {
  fw::UnitConfig config = cli::unit_config_or_stop(kProgram, s.config_file);
  const fw::CalibrationChoice calibration = fw::choose_calibration(config, s.calibration_file, s.uncalibrated);
  for (const std::string& e : calibration.errors) cli::report(kProgram, e);
  if (!calibration.ok) throw cli::Stop{cli::kBadCommandLine, ""};
  std::printf("driftless-replay: %s\n", calibration.description.c_str());
  if (s.settle_s) {
    config.estimator.schedule.settle_s = *s.settle_s;
    bool bad = false;
    for (const est::ConfigError& e : est::validate(config.estimator)) {
      std::fprintf(stderr, "driftless-replay: --settle-s %g: %s: %s\n", *s.settle_s, e.field.c_str(), e.message.c_str());
      bad = true;
    }
    if (bad) throw cli::Stop{cli::kBadCommandLine, ""};
  }
  return config;
}

// Creates --out; true when it was not there before.
bool create_output_folder(const Settings& s) {
  std::error_code ec;
  const bool created = !fs::exists(s.out_dir, ec);
  fs::create_directories(s.out_dir, ec);
  if (ec) throw cli::Stop{cli::kBadOutput, s.out_dir + ": cannot create the output folder: " + ec.message()};
  return created;
}

// A refused input leaves no partial or empty run folder behind to be taken for a replay: unless
// kept, the replay's files go, and the folder too when this run made it and nothing else is in it.
class OutputsUnlessKept {
 public:
  OutputsUnlessKept(fs::path dir, bool created_dir) : dir_(std::move(dir)), created_dir_(created_dir) {}
  OutputsUnlessKept(const OutputsUnlessKept&) = delete;
  OutputsUnlessKept& operator=(const OutputsUnlessKept&) = delete;
  ~OutputsUnlessKept() {
    if (kept_) return;
    std::error_code ec;  // best effort
    for (const char* name : {run::kCorrectedFile, run::kBiasFile, run::kRawFile}) fs::remove(dir_ / name, ec);
    if (created_dir_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
  }
  void keep() { kept_ = true; }

 private:
  fs::path dir_;
  bool created_dir_;
  bool kept_ = false;
};

// Feeds every recorded sample through the estimator into the output files.
replay::InputReport replay_samples(const Settings& s, replay::InputKind kind, replay::ReplayRun& replay_run) {
  const auto on_sample = [&replay_run](const run::RawRow& row, std::uint64_t index) { replay_run.step(row, index); };
  replay::InputReport report;
  try {
    report = kind == replay::InputKind::csv ? replay::read_csv_samples(s.input, s.skip_bad_rows, on_sample)
                                            : replay::read_recording_samples(s.input, on_sample);
  } catch (const std::runtime_error& e) {
    // Input errors name their file, line and column. (Write failures surface at finish().)
    throw cli::Stop{cli::kBadInput, e.what()};
  }
  try {
    replay_run.finish();
  } catch (const csv::CsvError& e) {
    throw cli::Stop{cli::kBadOutput, e.what()};
  }
  return report;
}

void report_input(const Settings& s, replay::InputKind kind, const replay::InputReport& report, const fw::UnitConfig& config,
                  std::uint64_t samples, bool commands_moved) {
  for (const auto& w : report.warnings) cli::report(kProgram, "warning: " + w);
  if (report.unit_calibration_id && *report.unit_calibration_id != config.estimator.calibration_id) {
    // A deliberate comparison is a legitimate use, so this warns rather than stops.
    std::fprintf(stderr,
                 "driftless-replay: warning: the unit ran with calibration %s, this replay with %s: the output is not "
                 "the unit's (pass the calibration file it ran with for a bit-identical replay)\n",
                 *report.unit_calibration_id == 0 ? "none" : fw::format_calibration_id(*report.unit_calibration_id).c_str(),
                 config.estimator.calibration_id == 0 ? "none" : fw::format_calibration_id(config.estimator.calibration_id).c_str());
  }
  if (report.skipped.torn_tail) std::fprintf(stderr, "driftless-replay: warning: %s\n", report.skipped.torn_tail->c_str());
  if (report.skipped.count > 0) {
    // A CSV row is skipped only on request; a recorded sample that fails its check always is.
    if (kind == replay::InputKind::csv) {
      std::fprintf(stderr, "driftless-replay: skipped %zu bad rows (--skip-bad-rows):\n", report.skipped.count);
    } else {
      std::fprintf(stderr, "driftless-replay: warning: skipped %zu damaged samples:\n", report.skipped.count);
    }
    for (const auto& m : report.skipped.first_messages) std::fprintf(stderr, "  %s\n", m.c_str());
    if (report.skipped.count > report.skipped.first_messages.size()) std::fprintf(stderr, "  ...\n");
  }
  if (report.missing_samples > 0) {
    std::fprintf(stderr,
                 "driftless-replay: warning: %llu raw samples are missing from the recording (first gap at t = %.6f s); "
                 "from there on the replay is not the unit's computation\n",
                 static_cast<unsigned long long>(report.missing_samples), report.first_gap_t_s.value_or(0.0));
  }
  if (samples == 0)
    throw cli::Stop{cli::kBadInput, s.input + ": no raw samples (DRIFTLESS_RAW_SAMPLE messages or CSV rows)"};
  if (!commands_moved) {
    std::fprintf(stderr,
                 "driftless-replay: warning: cmd1 and cmd2 never change in %llu samples: without the rotation only the "
                 "difference of the two sensors' biases is observable, so the output is not bias-corrected (see the "
                 "sigmas in bias.csv)\n",
                 static_cast<unsigned long long>(samples));
  }
}

void print_result(const Settings& s, replay::InputKind kind, const replay::ReplayRun& replay_run, const fw::UnitConfig& config,
                  int bias_every) {
  const auto& estimator = replay_run.estimator();
  constexpr double kDegPerHour = 180.0 / 3.14159265358979323846 * 3600.0;
  constexpr double kMilliG = 1000.0 / 9.80665;
  std::printf("driftless-replay: %s: %llu samples, t = %.3f .. %.3f s, settle_s %g, bias row every %d samples\n",
              s.input.c_str(), static_cast<unsigned long long>(replay_run.samples()), replay_run.first_t_s().value_or(0.0),
              replay_run.last_t_s(), config.estimator.schedule.settle_s, bias_every);
  std::printf("final bias estimates (each in its sensor's frame):\n");
  print_vector("gyro 1", estimator.gyro_filter().bias(0), kDegPerHour, "deg/h");
  print_vector("gyro 2", estimator.gyro_filter().bias(1), kDegPerHour, "deg/h");
  print_vector("accel 1", estimator.accel_filter().bias(0), kMilliG, "mg");
  print_vector("accel 2", estimator.accel_filter().bias(1), kMilliG, "mg");
  if (config.estimator.noise_tuning.enabled) {
    // Per sensor, as the configuration's noise_density: both sensors alike (only their sum is seen).
    const auto describe = [](const char* name, const auto& tuner, double scale, const char* unit) {
      const double configured = tuner.configured_density() / std::sqrt(2.0);
      const double in_use = tuner.density() / std::sqrt(2.0);
      std::printf("  %-22s %12.4g %s (configured %.4g; %s, %u cluster pairs, %u refused)\n", name, in_use * scale, unit,
                  configured * scale, tuner.tuned() ? "in use" : "not yet in use", tuner.pairs_used(), tuner.pairs_refused());
    };
    std::printf("white-noise density found in the data (per sensor):\n");
    describe("gyro", estimator.gyro_noise_tuner(), 180.0 / 3.14159265358979323846, "deg/s/sqrt(Hz)");
    describe("accel", estimator.accel_noise_tuner(), 1e6 / 9.80665, "ug/sqrt(Hz)");
  }
  std::printf("written:\n  %s (%llu rows)\n  %s (%zu rows)\n", (fs::path(s.out_dir) / run::kCorrectedFile).string().c_str(),
              static_cast<unsigned long long>(replay_run.samples()), (fs::path(s.out_dir) / run::kBiasFile).string().c_str(),
              replay_run.bias_rows());
  if (kind == replay::InputKind::recording) {
    std::printf("  %s (%llu rows)\n", (fs::path(s.out_dir) / run::kRawFile).string().c_str(),
                static_cast<unsigned long long>(replay_run.samples()));
  }
}

int replay_recording(const Settings& s) {
  const fw::UnitConfig config = replay_config(s);
  const int bias_every = s.bias_every.value_or(fw::bias_decimation(config));
  const bool created_dir = create_output_folder(s);
  const replay::InputKind kind = replay::detect_input_kind(s.input);
  // Declared before the run, so the run's files are closed before they are removed.
  OutputsUnlessKept outputs(s.out_dir, created_dir);
  std::optional<replay::ReplayRun> replay_run;
  try {
    replay_run.emplace(config.estimator, bias_every, s.out_dir, kind == replay::InputKind::recording);
  } catch (const csv::CsvError& e) {
    throw cli::Stop{cli::kBadOutput, e.what()};
  }
  const replay::InputReport report = replay_samples(s, kind, *replay_run);
  report_input(s, kind, report, config, replay_run->samples(), replay_run->commands_moved());
  outputs.keep();
  print_result(s, kind, *replay_run, config, bias_every);
  return cli::kSuccess;
}

}  // namespace

constexpr const char* kDescription =
    "Replay recorded raw samples through the unit's estimator, offline.";

int main(int argc, char** argv) {
  return cli::run_main<Settings>(kProgram, kDescription, argc, argv, describe_command_line, replay_recording);
}

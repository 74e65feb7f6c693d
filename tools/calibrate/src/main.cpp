// driftless-calibrate: fit the unit's calibration (scale/misalignment of both triads, gyro
// g-sensitivity, the servos' real end-point rotations) from recordings of the calibration
// procedure in docs/calibration.md, and write the calibration file the firmware and replay load.
// Exit status: 0 success, 1 bad input or a recording that does not follow the procedure,
// 2 bad command line, 3 output could not be written.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "driftless/calibrate/calibration_fit.hpp"
#include "driftless/calibrate/procedure_data.hpp"
#include "driftless/calibrate/recording.hpp"
#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/cli/unit_config_step.hpp"
#include "driftless/csv/csv_error.hpp"
#include "driftless/firmware/calibration_file.hpp"

namespace {

using namespace driftless;

constexpr const char* kProgram = "driftless-calibrate";

struct Settings {
  std::vector<std::string> recordings;
  std::string out = "calibration.toml";
  std::string config_file;
  cal::ProcedureSettings procedure;
  double latitude_deg = 0.0;
};

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

void describe_command_line(CLI::App& app, Settings& s) {
  app.add_option("RECORDING", s.recordings,
                 "tlogs written by `driftless --record`, or raw.csv files; several are fitted together "
                 "(each its own power-on, e.g. one per orientation)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--out", s.out, "the calibration file to write")->capture_default_str();
  app.add_option("--config", s.config_file,
                 "the unit's configuration file (servo schedule, geometry, noise densities); default: built-in");
  app.add_option("--latitude-deg", s.latitude_deg,
                 "geodetic latitude of the table, degrees: sets the Earth rate the gyros see at rest and the "
                 "normal gravity the accelerometers see; both are references of the fit")
      ->default_str("")
      ->required()
      ->check(cli::number_between(-90.0, 90.0));
  app.add_option("--table-rate-dps", s.procedure.table_rate_dps, "the table's constant swing rate, °/s")
      ->capture_default_str()
      ->check(cli::number_between(1.0, 200.0));
  app.footer(
      "Example:\n"
      "  driftless --scenario calibration-rig --uncalibrated --record cal.tlog --quiet\n"
      "  driftless-calibrate cal.tlog --latitude-deg 52.0 --out calibration.toml\n"
      "The recording must follow the procedure: six orientations (+z, -z, +x, -x, +y, -y up), each at rest\n"
      "with the servo schedule running, then swung about the vertical at --table-rate-dps.");
}

std::vector<cal::Recording> read_recordings(const Settings& s) {
  std::vector<cal::Recording> recordings;
  try {
    for (const std::string& path : s.recordings) {
      recordings.push_back(cal::read_calibration_recording(path));
      for (const std::string& w : recordings.back().warnings) cli::report(kProgram, "warning: " + w);
    }
  } catch (const std::runtime_error& e) {
    throw cli::Stop{cli::kBadInput, e.what()};
  }
  return recordings;
}

cal::CalibrationFit fit(const Settings& s, const std::vector<cal::Recording>& recordings, const fw::UnitConfig& config) {
  cal::CalibrationFit fit;
  try {
    const cal::ProcedureData data = cal::extract_procedure(recordings, config.estimator, s.procedure);
    fit = cal::fit_calibration(data, config.estimator, s.procedure);
  } catch (const cal::ProcedureError& e) {
    throw cli::Stop{cli::kBadInput, std::string("the recording does not follow the procedure: ") + e.what() + "\nnothing written"};
  }
  fit.file.created_utc = utc_now();
  fit.file.tool = std::string("driftless-calibrate ") + DRIFTLESS_CALIBRATE_VERSION;
  fit.file.recordings = s.recordings;
  return fit;
}

int write_calibration(const Settings& s, const cal::CalibrationFit& fit) {
  std::fputs(cal::format_fit_summary(fit).c_str(), stdout);
  std::string error;
  if (!fw::write_calibration_file(s.out, fit.file, error)) throw cli::Stop{cli::kBadOutput, error};
  std::printf("wrote %s\n", s.out.c_str());
  return cli::kSuccess;
}

int calibrate(Settings& s) {
  s.procedure.latitude_deg = s.latitude_deg;
  const fw::UnitConfig config = cli::unit_config_or_stop(kProgram, s.config_file);
  const std::vector<cal::Recording> recordings = read_recordings(s);
  return write_calibration(s, fit(s, recordings, config));
}

}  // namespace

constexpr const char* kDescription =
    "Fit the unit's calibration from recordings of the calibration procedure (docs/calibration.md).";

int main(int argc, char** argv) {
  return cli::run_main<Settings>(kProgram, kDescription, argc, argv, describe_command_line, calibrate);
}

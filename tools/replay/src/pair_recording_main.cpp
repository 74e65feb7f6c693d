// driftless-pair-recording: a two-sensor replay (raw.csv, truth.csv) made from a recording of one
// real IMU lying still, so that the estimator can be judged on a real part's errors
// (pair_recording.hpp says how the two sensors are made and what that leaves out).
// Exit status: 0 success, 1 bad input, 2 bad command line, 3 output could not be written.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/cli/unit_config_step.hpp"
#include "driftless/csv/csv_error.hpp"
#include "driftless/recording/run_writers.hpp"
#include "pair_recording.hpp"

namespace {

using namespace driftless;
namespace fs = std::filesystem;

constexpr const char* kProgram = "driftless-pair-recording";

struct Settings {
  std::string input;
  std::string config_file;
  std::string out_dir = "paired";
  double rate_hz = 100.0;
  int pairing = 0;
};

void describe_command_line(CLI::App& app, Settings& s) {
  app.add_option("RECORDING", s.input,
                 "CSV of one IMU lying still: gyro_x_dps,gyro_y_dps,gyro_z_dps (deg/s), acc_x_g,acc_y_g,acc_z_g (g), temp_C")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--config", s.config_file, "the unit's configuration (its geometry and schedule; default: built-in)");
  app.add_option("--rate-hz", s.rate_hz,
                 "the recording's samples are uniform at this rate; give the replay a config with the same sample_rate_hz")
      ->check(cli::positive_number());
  app.add_option("--pairing", s.pairing,
                 "0: sensor 2 backwards, turned x->y->z->x; 1: turned x->z->y->x; 2, 3: as 0, 1 with the sensors' "
                 "directions of time swapped")
      ->check(CLI::Range(0, replay::kPairings - 1));
  app.add_option("--out", s.out_dir, "folder for raw.csv and truth.csv")->capture_default_str();
  app.footer(
      "Sensor 1 carries the recording's errors as recorded, sensor 2 the recording backwards in time with its axes\n"
      "turned (--pairing chooses how); each is put on its servo, following the schedule, on a level unit at rest.\n"
      "A real MPU6050 logged at ~100 Hz; rate100.toml holds the line sample_rate_hz = 100:\n"
      "Example:\n"
      "  driftless-pair-recording mpu6050_static_10min.csv --out paired\n"
      "  driftless-replay paired/raw.csv --uncalibrated --config rate100.toml --out paired/replay\n"
      "  driftless-report paired/replay --truth paired/truth.csv");
}

int pair(const Settings& s) {
  const fw::UnitConfig config = cli::unit_config_or_stop(kProgram, s.config_file);
  std::vector<replay::SingleImuSample> recording;
  try {
    recording = replay::read_single_imu_csv(s.input);
  } catch (const csv::CsvError& e) {
    throw cli::Stop{cli::kBadInput, e.what()};
  }
  replay::PairingOptions options;
  options.sample_rate_hz = s.rate_hz;
  options.pairing = s.pairing;
  options.schedule = config.estimator.schedule;
  options.geometry = config.estimator.geometry;
  options.recorded_force_mps2 = replay::level_force_of(recording);
  std::error_code ec;
  fs::create_directories(s.out_dir, ec);
  if (ec) throw cli::Stop{cli::kBadOutput, s.out_dir + ": cannot create the output folder: " + ec.message()};
  const fs::path raw_path = fs::path(s.out_dir) / run::kRawFile;
  const fs::path truth_path = fs::path(s.out_dir) / run::kTruthFile;
  std::size_t rows = 0;
  try {
    run::RawWriter raw(raw_path);
    run::TruthWriter truth(truth_path);
    replay::pair_recording(recording, options, [&](const run::RawRow& r, const run::TruthRow& t) {
      raw.write(r);
      truth.write(t);
      ++rows;
    });
    raw.close();
    truth.close();
  } catch (const std::invalid_argument& e) {
    throw cli::Stop{cli::kBadInput, s.input + ": " + e.what()};
  } catch (const csv::CsvError& e) {
    throw cli::Stop{cli::kBadOutput, e.what()};
  }
  const run::Vec3& f = options.recorded_force_mps2;
  std::printf("%s: %s: %zu samples at %g Hz (%.1f s), pairing %d; the recorded sensor felt (%+.5f, %+.5f, %+.5f) m/s^2 at rest\n", kProgram,
              s.input.c_str(), rows, s.rate_hz, static_cast<double>(rows) / s.rate_hz, s.pairing, f[0], f[1], f[2]);
  std::printf("written:\n  %s\n  %s\n", raw_path.string().c_str(), truth_path.string().c_str());
  return cli::kSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_main<Settings>(kProgram, "Make a two-sensor replay from a recording of one IMU lying still.", argc, argv,
                                 describe_command_line, pair);
}

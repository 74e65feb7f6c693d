// The real program end to end: `driftless --serial pty` streams ten simulated minutes of the lab
// scenario into a pseudo-terminal; this test is the laptop on the other side.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "driftless/csv/csv_reader.hpp"
#include "common/program_launcher.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/parser.hpp"

extern char** environ;

namespace driftless::test {
namespace {

struct Decoded {
  mav::ParserStats stats;
  std::uint64_t heartbeats = 0, highres = 0, raw = 0, status = 0;
  std::optional<mav::msg::DriftlessBias> last_bias;
  std::optional<mav::msg::DriftlessStatus> last_status;
  std::string program_output;
  int exit_status = -1;
};

// Starts the program, reads its "serial: pty PATH" line, then decodes everything from the pty.
Decoded run_and_decode(const std::vector<std::string>& args) {
  Decoded d;
  int out_pipe[2];
  if (pipe(out_pipe) != 0) return d;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  const std::vector<std::string> launched = launched_argv(args);
  std::vector<char*> argv;
  for (const auto& a : launched) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) return d;
  close(out_pipe[1]);
  FILE* out = fdopen(out_pipe[0], "r");
  char line[512];
  std::string pty;
  while (pty.empty() && std::fgets(line, sizeof line, out) != nullptr) {
    d.program_output += line;
    const std::string s(line);
    if (s.rfind("serial: pty ", 0) == 0) pty = s.substr(12, s.find_last_not_of("\r\n") - 11);
  }
  const int fd = pty.empty() ? -1 : open(pty.c_str(), O_RDONLY | O_NOCTTY);
  if (fd >= 0) {
    termios tio{};
    tcgetattr(fd, &tio);
    cfmakeraw(&tio);
    tcsetattr(fd, TCSANOW, &tio);
    mav::Parser parser;
    std::array<std::uint8_t, 4096> buf{};
    for (;;) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 10000) <= 0) break;  // nothing for 10 s: the program has gone
      const ssize_t n = read(fd, buf.data(), buf.size());
      if (n <= 0) break;  // EIO once the program closed its side
      parser.feed(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)), [&](const mav::Frame& f) {
        if (mav::decode<mav::msg::Heartbeat>(f)) ++d.heartbeats;
        if (mav::decode<mav::msg::HighresImu>(f)) ++d.highres;
        if (mav::decode<mav::msg::DriftlessRawSample>(f)) ++d.raw;
        if (auto b = mav::decode<mav::msg::DriftlessBias>(f)) d.last_bias = b;
        if (auto s = mav::decode<mav::msg::DriftlessStatus>(f)) {
          ++d.status;
          d.last_status = s;
        }
      });
    }
    d.stats = parser.stats();
    close(fd);
  }
  while (std::fgets(line, sizeof line, out) != nullptr) d.program_output += line;
  std::fclose(out);
  int status = 0;
  waitpid(pid, &status, 0);
  d.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  posix_spawn_file_actions_destroy(&actions);
  return d;
}

TEST(FirmwareEndToEnd, TenSimulatedMinutesThroughAPtyDecodeCleanAndConverge) {
  const std::string truth = (std::filesystem::temp_directory_path() / "driftless_e2e_truth.csv").string();
  // The ideal preset: the bias model is then the whole truth, so "within σ" is a fair test of the
  // method and the plumbing. Uncalibrated scale, misalignment and g-sensitivity (the datasheet
  // preset) bias the estimates beyond σ; that is the calibration issue's to remove.
  const Decoded d = run_and_decode({DRIFTLESS_EXE, "--scenario", "lab", "--preset", "ideal", "--uncalibrated", "--duration", "600",
                                    "--seed", "21", "--serial", "pty", "--truth", truth, "--quiet"});
  ASSERT_EQ(d.exit_status, 0) << d.program_output;
  EXPECT_EQ(d.stats.crc_errors, 0u);
  EXPECT_EQ(d.stats.sequence_gaps, 0u);
  EXPECT_EQ(d.stats.bytes_dropped, 0u);
  EXPECT_GE(d.heartbeats, 599u);
  EXPECT_NEAR(static_cast<double>(d.highres), 600.0 * 200.0, 0.01 * 600.0 * 200.0);
  EXPECT_EQ(d.raw, d.highres);
  ASSERT_TRUE(d.last_status.has_value());
  EXPECT_EQ(d.last_status->tx_frames_dropped, 0u);
  ASSERT_TRUE(d.last_bias.has_value());

  // The last truth row against the last bias message.
  csv::CsvReader reader(truth);
  std::vector<std::size_t> col;
  for (const char* name : {"bg1_x", "bg1_y", "bg1_z", "bg2_x", "bg2_y", "bg2_z", "ba1_x", "ba1_y", "ba1_z", "ba2_x", "ba2_y", "ba2_z"})
    col.push_back(reader.require_column(name));
  std::array<double, 12> last{};
  while (reader.next_row()) {
    for (std::size_t i = 0; i < col.size(); ++i) last[i] = reader.number(col[i]);
  }
  const auto& b = *d.last_bias;
  const std::array<std::array<float, 3>, 4> estimate{b.gyro_bias1, b.gyro_bias2, b.accel_bias1, b.accel_bias2};
  const std::array<std::array<float, 3>, 4> sigma{b.gyro_bias1_sigma, b.gyro_bias2_sigma, b.accel_bias1_sigma, b.accel_bias2_sigma};
  for (std::size_t q = 0; q < 4; ++q) {
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_LT(std::abs(estimate[q][a] - last[3 * q + a]), 4.0 * sigma[q][a])
          << "bias " << q << " axis " << a << ": estimate " << estimate[q][a] << " truth " << last[3 * q + a] << " σ " << sigma[q][a];
    }
  }
  EXPECT_NE(d.program_output.find("samples:"), std::string::npos) << d.program_output;
}

TEST(FirmwareEndToEnd, RefusesAStreamTheBaudRateCannotCarry) {
  const Decoded d = run_and_decode({DRIFTLESS_EXE, "--uncalibrated", "--duration", "1", "--serial", "pty", "--baud", "115200", "--quiet"});
  EXPECT_EQ(d.exit_status, 2);
}

TEST(FirmwareEndToEnd, RefusesToStartWithoutACalibrationUnlessToldTo) {
  const Decoded d = run_and_decode({DRIFTLESS_EXE, "--duration", "1", "--serial", "pty", "--quiet"});
  EXPECT_EQ(d.exit_status, 2);
  EXPECT_EQ(d.program_output.find("serial: pty"), std::string::npos) << "started without a calibration";
}

TEST(FirmwareEndToEnd, StatusAndSummaryNameTheLoadedCalibration) {
  fw::CalibrationFile file;
  for (std::size_t i = 0; i < 2; ++i) {
    file.calibration.sensors[i].accel_scale_misalignment(0, 0) = 1.01;
    file.calibration.sensors[i].gyro_g_sensitivity(1, 2) = 1.5e-4;
    file.calibration.endpoints[i] = est::EndpointCalibration{};
    file.calibration.endpoints[i]->sensor_to_body[0] =
        est::sensor_to_body<double>(est::Geometry{}, static_cast<int>(i), -1.5707963267948966);
    file.calibration.endpoints[i]->sensor_to_body[1] =
        est::sensor_to_body<double>(est::Geometry{}, static_cast<int>(i), 1.5707963267948966);
  }
  file.calibration.id = est::calibration_id(file.calibration);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("driftless_e2e_calibration_" + std::to_string(getpid()) + ".toml")).string();
  std::string error;
  ASSERT_TRUE(fw::write_calibration_file(path, file, error)) << error;
  const Decoded d = run_and_decode({DRIFTLESS_EXE, "--calibration", path, "--duration", "5", "--serial", "pty", "--quiet"});
  ASSERT_EQ(d.exit_status, 0) << d.program_output;
  ASSERT_TRUE(d.last_status.has_value());
  EXPECT_EQ(d.last_status->calibration_id, file.calibration.id);
  EXPECT_NE(d.program_output.find("calibration " + fw::format_calibration_id(file.calibration.id)), std::string::npos)
      << d.program_output;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace driftless::test

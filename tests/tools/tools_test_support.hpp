#pragma once
// Shared pieces of the laptop-tool tests: a scratch folder per test, running a tool, and a
// synthetic unit stream built the way the firmware builds it (estimator fed float-rounded
// samples, HIGHRES_IMU + DRIFTLESS_RAW_SAMPLE per sample, DRIFTLESS_BIAS every 20th, STATUS and
// HEARTBEAT once a second).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/program_launcher.hpp"
#include "driftless/estimator/estimator.hpp"
#include "driftless/estimator/geometry.hpp"
#include "driftless/estimator/schedule.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/recording/tlog.hpp"

namespace driftless::tools_test {

namespace fs = std::filesystem;

inline fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir = fs::temp_directory_path() / ("driftless_tools_" + std::string(info->test_suite_name()) + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `command` (shell words, a program of ours first) with stdout/stderr captured into dir; returns the exit status.
inline int run_tool(const std::string& command, const fs::path& dir) {
  const std::string full = driftless::test::shell_launcher_prefix() + command + " >'" + (dir / "stdout.txt").string() + "' 2>'" + (dir / "stderr.txt").string() + "'";
  const int status = std::system(full.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// A calibration that matters: g-sensitivity and scale in every sensor, end points off nominal.
inline fw::CalibrationFile test_calibration() {
  fw::CalibrationFile file;
  for (std::size_t i = 0; i < 2; ++i) {
    file.calibration.sensors[i].accel_scale_misalignment(1, 1) = 1.02;
    file.calibration.sensors[i].gyro_scale_misalignment(0, 1) = 0.01;
    file.calibration.sensors[i].gyro_g_sensitivity(2, 0) = 1.7e-4;
    est::EndpointCalibration ends;
    for (std::size_t e = 0; e < 2; ++e)
      ends.sensor_to_body[e] = est::sensor_to_body<double>(est::Geometry{}, static_cast<int>(i), ends.angle_rad[e] + 0.01);
    file.calibration.endpoints[i] = ends;
  }
  file.calibration.id = est::calibration_id(file.calibration);
  return file;
}

// One frame of a synthetic stream and the message it carries.
struct EncodedFrame {
  std::vector<std::uint8_t> bytes;
  std::uint32_t message_id = 0;
  std::size_t index_in_kind = 0;  // n-th HIGHRES_IMU, n-th RAW_SAMPLE, ...
};

struct SyntheticStream {
  std::vector<EncodedFrame> frames;
  std::vector<mav::msg::HighresImu> highres;
  std::vector<mav::msg::DriftlessRawSample> raw;
  std::vector<mav::msg::DriftlessBias> bias;
  std::vector<mav::msg::DriftlessStatus> status;
};

// Small deterministic noise in [-0.5, 0.5) (a 64-bit LCG: identical on every standard library).
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double uniform() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) / 9007199254740992.0 - 0.5;
  }

 private:
  std::uint64_t state_;
};

inline std::array<float, 3> to_float3(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
inline Eigen::Vector3d widen(const std::array<float, 3>& v) {
  return {static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
}

// What the synthetic unit experiences (a still unit with constant biases).
inline const Eigen::Vector3d kOmegaB(1.0e-5, -2.0e-5, 6.0e-5);
inline const Eigen::Vector3d kForceB(0.1, -0.2, 9.8);
inline const std::array<Eigen::Vector3d, 2> kGyroBias{Eigen::Vector3d(0.02, -0.01, 0.005), Eigen::Vector3d(-0.015, 0.03, 0.01)};
inline const std::array<Eigen::Vector3d, 2> kAccelBias{Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(-0.1, 0.25, -0.3)};

// `samples` at 200 Hz of a stationary unit with constant biases, run through the estimator.
inline SyntheticStream make_stream(std::size_t samples, std::uint64_t seed = 1) {
  SyntheticStream s;
  const est::EstimatorConfig config;
  est::Estimator<double> estimator(config);
  mav::Encoder encoder(1, 200);
  Lcg noise(seed);
  const Eigen::Vector3d omega_b = kOmegaB;
  const Eigen::Vector3d force_b = kForceB;
  const std::array<Eigen::Vector3d, 2> gyro_bias = kGyroBias;
  const std::array<Eigen::Vector3d, 2> accel_bias = kAccelBias;
  const auto push = [&s, &encoder](const auto& message, std::size_t index) {
    std::array<std::uint8_t, mav::max_frame_length_v2> buffer{};
    const std::size_t n = encoder.encode(message, buffer);
    s.frames.push_back({std::vector<std::uint8_t>(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n)),
                        std::decay_t<decltype(message)>::info.id, index});
  };
  for (std::size_t k = 0; k < samples; ++k) {
    const std::uint64_t time_usec = 1'000'000 + 5'000 * k;
    const double t_s = static_cast<double>(time_usec) / 1e6;
    const est::ScheduleState st = est::schedule_at(config.schedule, t_s - 1.0);
    est::DualImuSample in;
    in.t_s = t_s;
    mav::msg::DriftlessRawSample raw;
    raw.time_usec = time_usec;
    raw.sample_seq = static_cast<std::uint32_t>(k);
    for (int i = 0; i < 2; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const float command = static_cast<float>(st.command_rad[u]);
      const Eigen::Matrix3d r = est::sensor_to_body(config.geometry, i, static_cast<double>(command));
      const Eigen::Vector3d g = r.transpose() * omega_b + gyro_bias[u] + 1e-3 * Eigen::Vector3d(noise.uniform(), noise.uniform(), noise.uniform());
      const Eigen::Vector3d a = r.transpose() * force_b + accel_bias[u] + 2e-2 * Eigen::Vector3d(noise.uniform(), noise.uniform(), noise.uniform());
      (i == 0 ? raw.gyro1 : raw.gyro2) = to_float3(g);
      (i == 0 ? raw.accel1 : raw.accel2) = to_float3(a);
      (i == 0 ? raw.cmd_angle1 : raw.cmd_angle2) = command;
    }
    // The estimator gets exactly what the message carries, widened (as the firmware does).
    in.command_rad = {static_cast<double>(raw.cmd_angle1), static_cast<double>(raw.cmd_angle2)};
    in.gyro_radps = {widen(raw.gyro1), widen(raw.gyro2)};
    in.accel_mps2 = {widen(raw.accel1), widen(raw.accel2)};
    raw.temp1 = 25.0f + 0.001f * static_cast<float>(k);
    raw.temp2 = 26.0f;
    in.temp_c = {static_cast<double>(raw.temp1), static_cast<double>(raw.temp2)};
    raw.flags = 0x3F;
    // The two chips' phases drift apart: sensor 2's offset sweeps the whole ±2.5 ms.
    raw.sensor2_offset = static_cast<std::int16_t>(-2400 + static_cast<int>((37 * k) % 4800));
    in.sensor2_offset_s = static_cast<double>(raw.sensor2_offset) / 1e6;
    const est::EstimatorOutput& out = estimator.step(in);
    raw.output_flags = out.flags;

    mav::msg::HighresImu imu;
    imu.time_usec = time_usec;
    imu.xgyro = static_cast<float>(out.gyro_radps.x());
    imu.ygyro = static_cast<float>(out.gyro_radps.y());
    imu.zgyro = static_cast<float>(out.gyro_radps.z());
    imu.xacc = static_cast<float>(out.accel_mps2.x());
    imu.yacc = static_cast<float>(out.accel_mps2.y());
    imu.zacc = static_cast<float>(out.accel_mps2.z());
    push(imu, s.highres.size());
    s.highres.push_back(imu);
    push(raw, s.raw.size());
    s.raw.push_back(raw);
    if ((k + 1) % 20 == 0) {
      mav::msg::DriftlessBias b;
      b.time_usec = time_usec;
      b.gyro_bias1 = to_float3(estimator.gyro_filter().bias(0));
      b.gyro_bias2 = to_float3(estimator.gyro_filter().bias(1));
      b.accel_bias1 = to_float3(estimator.accel_filter().bias(0));
      b.accel_bias2 = to_float3(estimator.accel_filter().bias(1));
      b.gyro_bias1_sigma = to_float3(estimator.gyro_filter().sigma(0));
      b.gyro_bias2_sigma = to_float3(estimator.gyro_filter().sigma(1));
      b.accel_bias1_sigma = to_float3(estimator.accel_filter().sigma(0));
      b.accel_bias2_sigma = to_float3(estimator.accel_filter().sigma(1));
      push(b, s.bias.size());
      s.bias.push_back(b);
    }
    if (k % 200 == 0) {
      mav::msg::Heartbeat hb;
      push(hb, 0);
      mav::msg::DriftlessStatus st_msg;
      st_msg.time_usec = time_usec + 100;
      // A bit no estimator sets: rows flagged from STATUS are recognisable.
      st_msg.output_flags = static_cast<std::uint16_t>(0x8000u | s.status.size());
      push(st_msg, s.status.size());
      s.status.push_back(st_msg);
    }
  }
  return s;
}

// The stream as a tlog, records 2.5 ms apart; `record_offsets` gets where each record starts.
inline std::vector<std::uint8_t> tlog_bytes(const SyntheticStream& s, std::vector<std::size_t>* record_offsets = nullptr) {
  std::ostringstream out;
  mav::TlogWriter writer(out);
  std::uint64_t stamp = 1'700'000'000'000'000ULL;
  for (const EncodedFrame& f : s.frames) {
    if (record_offsets != nullptr) record_offsets->push_back(static_cast<std::size_t>(out.tellp()));
    writer.write(stamp += 2500, f.bytes);
  }
  const std::string text = out.str();
  return {text.begin(), text.end()};
}

inline void write_bytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Every program of the project a user runs, by name and built path.
struct ToolProgram {
  const char* name;
  const char* exe;
};

inline const std::vector<ToolProgram>& tool_programs() {
  static const std::vector<ToolProgram> all{
      {"driftless", DRIFTLESS_FIRMWARE_EXE},         {"driftless-calibrate", DRIFTLESS_CALIBRATE_EXE},
      {"driftless-recv", DRIFTLESS_RECV_EXE},        {"driftless-replay", DRIFTLESS_REPLAY_EXE},
      {"driftless-report", DRIFTLESS_REPORT_EXE},    {"driftless-allan", DRIFTLESS_ALLAN_EXE},
      {"driftless-bench", DRIFTLESS_BENCH_EXE},      {"driftless-pair-recording", DRIFTLESS_PAIR_RECORDING_EXE},
      {"driftless-calibration-page", DRIFTLESS_CALIBRATION_PAGE_EXE}};
  return all;
}

// Test names and failure messages show the program's name.
inline void PrintTo(const ToolProgram& program, std::ostream* os) { *os << program.name; }

}  // namespace driftless::tools_test

// Writes the committed seed corpus of the fuzz harnesses (tests/fuzz/corpus/<harness>/) from the
// project's own encoder, tlog and CSV writers and calibration writer, so the seeds are the formats
// the unit and the tools really produce. Usage: driftless_fuzz_seeds SOURCE_DIR OUT_DIR
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "driftless/firmware/calibration_file.hpp"
#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/status_text.hpp"
#include "driftless/recording/run_writers.hpp"
#include "driftless/recording/tlog.hpp"

namespace {

namespace fs = std::filesystem;
using namespace driftless;
using Bytes = std::vector<std::uint8_t>;

void write_file(const fs::path& path, const Bytes& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}
void write_file(const fs::path& path, const std::string& text) { write_file(path, Bytes(text.begin(), text.end())); }

// Payload byte i is (i % 120) + 1 (seed), so every field is non-zero and floats stay finite.
template <typename Message>
Message distinct_message(std::uint8_t seed) {
  mav::PayloadBuffer bytes{};
  for (std::size_t i = 0; i < Message::info.max_payload_length; ++i) bytes[i] = static_cast<std::uint8_t>((i + seed) % 120 + 1);
  return Message::unpack(bytes);
}

template <typename Message>
Bytes frame(mav::Encoder& encoder, const Message& message) {
  Bytes out(mav::max_frame_length_v2);
  out.resize(encoder.encode(message, out));
  return out;
}

void append(Bytes& to, const Bytes& more) { to.insert(to.end(), more.begin(), more.end()); }

Bytes all_messages(mav::Encoder& encoder, std::uint8_t seed) {
  Bytes out;
  append(out, frame(encoder, distinct_message<mav::msg::Heartbeat>(seed)));
  append(out, frame(encoder, distinct_message<mav::msg::HighresImu>(seed)));
  append(out, frame(encoder, distinct_message<mav::msg::CommandLong>(seed)));
  append(out, frame(encoder, distinct_message<mav::msg::CommandAck>(seed)));
  append(out, frame(encoder, distinct_message<mav::msg::DriftlessRawSample>(seed)));
  append(out, frame(encoder, distinct_message<mav::msg::DriftlessBias>(seed)));
  append(out, frame(encoder, distinct_message<mav::msg::DriftlessStatus>(seed)));
  return out;
}

// A frame with the signed flag and 13 signature bytes (the CRC covers the flag).
Bytes signed_frame(mav::Encoder& encoder) {
  Bytes out = frame(encoder, distinct_message<mav::msg::DriftlessBias>(3));
  out[2] = mav::incompat_flag_signed;
  const std::size_t crc_offset = mav::header_length_v2 + out[1];
  mav::Crc16Mcrf4xx crc;
  crc.add(std::span<const std::uint8_t>(out).subspan(1, crc_offset - 1));
  crc.add(mav::msg::DriftlessBias::info.crc_extra);
  out[crc_offset] = static_cast<std::uint8_t>(crc.value() & 0xFF);
  out[crc_offset + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
  for (std::uint8_t i = 0; i < mav::signature_length; ++i) out.push_back(static_cast<std::uint8_t>(0x30 + i));
  return out;
}

void mavlink_seeds(const fs::path& dir) {
  mav::Encoder encoder(1, 191);
  write_file(dir / "heartbeat", frame(encoder, distinct_message<mav::msg::Heartbeat>(0)));
  write_file(dir / "raw_sample", frame(encoder, distinct_message<mav::msg::DriftlessRawSample>(0)));
  write_file(dir / "status", frame(encoder, distinct_message<mav::msg::DriftlessStatus>(0)));
  write_file(dir / "every_message", all_messages(encoder, 5));
  write_file(dir / "signed_then_heartbeat", [&] {
    Bytes b = signed_frame(encoder);
    append(b, frame(encoder, mav::msg::Heartbeat{}));
    return b;
  }());
  write_file(dir / "status_texts", [&] {  // a text in three chunks, then one that fits a frame
    Bytes b;
    const auto add = [&](const mav::msg::Statustext& m) { append(b, frame(encoder, m)); };
    mav::status_text_chunks(mav::MavSeverity::critical, std::string(120, 'w'), 4, add);
    mav::status_text_chunks(mav::MavSeverity::info, "short", 0, add);
    return b;
  }());
  write_file(dir / "noise_between_frames", [&] {
    Bytes b = {0x00, 0xFD, 0x07, 0x55, 0xFE, 0x01};
    append(b, frame(encoder, distinct_message<mav::msg::HighresImu>(9)));
    b.insert(b.end(), {0xFD, 0xFF, 0x00, 0x00});
    Bytes cut = frame(encoder, distinct_message<mav::msg::DriftlessBias>(2));
    cut.resize(cut.size() / 2);
    append(b, cut);
    append(b, frame(encoder, mav::msg::Heartbeat{}));
    return b;
  }());
}

Bytes command(mav::Encoder& encoder, mav::DriftlessCommand id, float p1, float p2, std::uint8_t target_system,
              std::uint8_t target_component) {
  mav::msg::CommandLong c{};
  c.command = static_cast<std::uint16_t>(id);
  c.param1 = p1;
  c.param2 = p2;
  c.target_system = target_system;
  c.target_component = target_component;
  return frame(encoder, c);
}

void command_seeds(const fs::path& dir) {
  using C = mav::DriftlessCommand;
  mav::Encoder ground(255, 190);
  const auto with_chunk = [](std::uint8_t chunk, Bytes bytes) {
    bytes.insert(bytes.begin(), chunk);
    return bytes;
  };
  write_file(dir / "start_rotation", with_chunk(63, command(ground, C::start_rotation, 0, 0, 1, 191)));
  write_file(dir / "stop_and_reset", [&] {
    Bytes b = command(ground, C::stop_rotation, 0, 0, 1, 0);
    append(b, command(ground, C::reset_filter, 0, 0, 0, 0));
    return with_chunk(7, b);
  }());
  write_file(dir / "decimations", [&] {
    Bytes b = command(ground, C::set_highres_imu_decimation, 4, 0, 1, 191);
    append(b, command(ground, C::set_raw_bias_decimation, 2, 40, 1, 191));
    append(b, command(ground, C::set_raw_bias_decimation, 0.5F, -1, 1, 191));  // refused
    append(b, command(ground, C::set_highres_imu_decimation, std::numeric_limits<float>::quiet_NaN(), 0, 1, 191));
    return with_chunk(0, b);
  }());
  write_file(dir / "not_for_us_and_unknown", [&] {
    Bytes b = command(ground, C::start_rotation, 0, 0, 9, 191);
    append(b, command(ground, static_cast<C>(400), 0, 0, 1, 191));
    append(b, frame(ground, mav::msg::Heartbeat{}));
    return with_chunk(31, b);
  }());
}

std::string tlog_of(const std::vector<Bytes>& frames, std::uint64_t first_stamp) {
  std::ostringstream out(std::ios::binary);
  mav::TlogWriter writer(out);
  for (std::size_t i = 0; i < frames.size(); ++i) writer.write(first_stamp + 5000 * i, frames[i]);
  return out.str();
}

void tlog_seeds(const fs::path& dir) {
  mav::Encoder unit(1, 191);
  std::vector<Bytes> frames;
  for (std::uint8_t i = 0; i < 4; ++i) {
    frames.push_back(frame(unit, distinct_message<mav::msg::HighresImu>(i)));
    frames.push_back(frame(unit, distinct_message<mav::msg::DriftlessRawSample>(i)));
  }
  frames.push_back(frame(unit, distinct_message<mav::msg::DriftlessStatus>(1)));
  frames.push_back(frame(unit, mav::msg::Heartbeat{}));
  const std::string log = tlog_of(frames, 1'700'000'000'000'000ULL);
  write_file(dir / "ten_records.tlog", log);
  std::string damaged = log;
  const std::size_t third = 3 * 8 + frames[0].size() + frames[1].size() + frames[2].size();
  damaged[third + 8 + 1] = static_cast<char>(damaged[third + 8 + 1] + 40);  // a length byte
  write_file(dir / "damaged_length.tlog", damaged);
  write_file(dir / "cut_off.tlog", log.substr(0, log.size() - 7));
  write_file(dir / "signed.tlog", tlog_of({signed_frame(unit), frame(unit, mav::msg::Heartbeat{})}, 42));
}

est::Calibration example_calibration() {
  est::Calibration c;
  for (std::size_t i = 0; i < 2; ++i) {
    const double k = static_cast<double>(i + 1);
    c.sensors[i].accel_scale_misalignment << 1.0 + 0.01 * k, 0.002, -0.001, 0.002, 0.99, 0.003, -0.001, 0.003, 1.004;
    c.sensors[i].gyro_scale_misalignment << 1.02, 0.01 * k, 0.0, -0.01, 0.97, 0.004, 0.002, -0.003, 1.003;
    c.sensors[i].gyro_g_sensitivity = Eigen::Matrix3d::Constant(1.7e-4 / k);
    est::EndpointCalibration ends;
    ends.angle_rad = {-std::numbers::pi / 2 - 0.001 * k, std::numbers::pi / 2 + 0.0007};
    const Eigen::Vector3d axis = i == 0 ? Eigen::Vector3d(0.01, 0.02, 1.0).normalized() : Eigen::Vector3d(1.0, -0.01, 0.02).normalized();
    ends.sensor_to_body[0] = Eigen::AngleAxisd(-1.55, axis).toRotationMatrix();
    ends.sensor_to_body[1] = Eigen::AngleAxisd(1.6, axis).toRotationMatrix();
    c.endpoints[i] = ends;
  }
  c.landing_sigma_rad = {0.0021, std::nullopt};
  c.id = est::calibration_id(c);
  return c;
}

void calibration_seeds(const fs::path& dir) {
  fw::CalibrationFile file;
  file.calibration = example_calibration();
  file.created_utc = "2026-12-14T05:00:00Z";
  file.tool = "driftless_fuzz_seeds";
  file.recordings = {"cal.tlog"};
  file.latitude_deg = 52.0;
  file.table_rate_dps = 30.0;
  file.residuals.rest_windows = {600, 580};
  write_file(dir / "calibration.toml", fw::format_calibration_file(file));
  fw::CalibrationFile gyro_only = file;
  gyro_only.calibration.endpoints = {};
  gyro_only.calibration.landing_sigma_rad = {};
  write_file(dir / "no_endpoints.toml", fw::format_calibration_file(gyro_only));
}

void csv_seeds(const fs::path& replay_dir, const fs::path& allan_dir) {
  fs::create_directories(replay_dir);
  fs::create_directories(allan_dir);
  {
    run::RawWriter raw(replay_dir / "raw.csv");
    for (int i = 0; i < 4; ++i) {
      run::RawRow row;
      row.t_s = 0.112 + 0.005 * i;
      row.command_rad = {-std::numbers::pi / 2, i < 2 ? -std::numbers::pi / 2 : std::numbers::pi / 2};
      row.gyro_radps[0] = {1e-3 * i, -2e-4, 3.5e-5};
      row.accel_mps2[0] = {0.01, -0.02, 9.80665};
      row.gyro_radps[1] = {2e-4, 1e-3, -7e-5};
      row.accel_mps2[1] = {9.79, 0.03, -0.01};
      if (i == 3) {  // sensor 2 delivered nothing for this sample
        const double nan = std::numeric_limits<double>::quiet_NaN();
        row.gyro_radps[1] = {nan, nan, nan};
        row.accel_mps2[1] = {nan, nan, nan};
      }
      row.temp_c = {25.5, 26.25};
      raw.write(row);
    }
    raw.close();
  }
  {
    run::CorrectedWriter corrected(allan_dir / "corrected.csv");
    for (int i = 0; i < 16; ++i) {
      run::CorrectedRow row;
      row.t_s = 0.112 + 0.005 * i;
      row.gyro_radps = {1e-5 * std::sin(i), -2e-6 * i, 3e-6};
      row.accel_mps2 = {0.001, -0.002, 9.80665};
      row.flags = 7;
      corrected.write(row);
    }
    corrected.close();
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: driftless_fuzz_seeds SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  const fs::path source = argv[1];
  const fs::path out = argv[2];
  mavlink_seeds(out / "fuzz_mavlink_parser");
  command_seeds(out / "fuzz_command_handler");
  tlog_seeds(out / "fuzz_tlog_reader");
  calibration_seeds(out / "fuzz_calibration_toml");
  csv_seeds(out / "fuzz_replay_csv", out / "fuzz_allan_csv");
  fs::create_directories(out / "fuzz_config_toml");
  fs::copy_file(source / "firmware/config/driftless.toml", out / "fuzz_config_toml/driftless.toml",
                fs::copy_options::overwrite_existing);
  write_file(out / "fuzz_config_toml/small.toml",
             std::string("sample_rate_hz = 200\n[schedule]\ndwell_s = 10\n[link]\nbaud = 921600\nraw_decimation = 2\n"
                         "[imu]\nread_mode = \"burst\"\n[calibration]\nfile = \"cal.toml\"\n"));
  return 0;
}

// driftless-recv end to end: a corrupted byte stream, a truncated and a damaged tlog, a live
// pseudo-terminal. Every row written must be a frame that was sent intact, and every intact frame
// must give its row.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <chrono>
#include <map>
#include <thread>

#include "driftless/hal/posix/serial_port.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/status_text.hpp"
#include "driftless/recording/tlog.hpp"
#include "driftless/runfiles/run_readers.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

struct Kept {
  std::vector<bool> highres, raw, bias;
};

Kept all_kept(const SyntheticStream& s, bool value) {
  return {std::vector<bool>(s.highres.size(), value), std::vector<bool>(s.raw.size(), value),
          std::vector<bool>(s.bias.size(), value)};
}

void mark(Kept& kept, const EncodedFrame& f, bool value) {
  if (f.message_id == mav::msg::HighresImu::info.id) kept.highres[f.index_in_kind] = value;
  if (f.message_id == mav::msg::DriftlessRawSample::info.id) kept.raw[f.index_in_kind] = value;
  if (f.message_id == mav::msg::DriftlessBias::info.id) kept.bias[f.index_in_kind] = value;
}

// Checks the three CSV files against exactly the kept messages, field by field.
void expect_rows_are_kept_messages(const fs::path& out, const SyntheticStream& s, const Kept& kept) {
  const auto corrected = run::read_corrected_file(out / "corrected.csv");
  std::size_t row = 0;
  for (std::size_t k = 0; k < s.highres.size(); ++k) {
    if (!kept.highres[k]) continue;
    ASSERT_LT(row, corrected.size()) << "intact HIGHRES_IMU " << k << " has no row";
    const auto& m = s.highres[k];
    const auto& r = corrected[row++];
    ASSERT_EQ(r.t_s, static_cast<double>(m.time_usec) / 1e6) << "row " << row;
    EXPECT_EQ(r.gyro_radps[0], static_cast<double>(m.xgyro));
    EXPECT_EQ(r.gyro_radps[2], static_cast<double>(m.zgyro));
    EXPECT_EQ(r.accel_mps2[1], static_cast<double>(m.yacc));
    if (kept.raw[k]) {
      EXPECT_EQ(r.flags, s.raw[k].output_flags) << "row " << row;
    } else {
      EXPECT_TRUE(r.flags == 0 || (r.flags & 0x8000) != 0) << "row " << row << " flags " << r.flags;
    }
  }
  EXPECT_EQ(row, corrected.size()) << "rows that were never sent intact";

  const auto raw = run::read_raw_file(out / "raw.csv");
  row = 0;
  for (std::size_t k = 0; k < s.raw.size(); ++k) {
    if (!kept.raw[k]) continue;
    ASSERT_LT(row, raw.size());
    const auto& m = s.raw[k];
    const auto& r = raw[row++];
    ASSERT_EQ(r.t_s, static_cast<double>(m.time_usec) / 1e6);
    EXPECT_EQ(r.command_rad[0], static_cast<double>(m.cmd_angle1));
    EXPECT_EQ(r.gyro_radps[1][2], static_cast<double>(m.gyro2[2]));
    EXPECT_EQ(r.accel_mps2[0][0], static_cast<double>(m.accel1[0]));
    EXPECT_EQ(r.temp_c[0], static_cast<double>(m.temp1));
  }
  EXPECT_EQ(row, raw.size());

  const auto bias = run::read_bias_file(out / "bias.csv");
  row = 0;
  for (std::size_t k = 0; k < s.bias.size(); ++k) {
    if (!kept.bias[k]) continue;
    ASSERT_LT(row, bias.size());
    const auto& m = s.bias[k];
    const auto& r = bias[row++];
    ASSERT_EQ(r.t_s, static_cast<double>(m.time_usec) / 1e6);
    EXPECT_EQ(r.gyro_bias_radps[1][0], static_cast<double>(m.gyro_bias2[0]));
    EXPECT_EQ(r.accel_sigma_mps2[1][2], static_cast<double>(m.accel_bias2_sigma[2]));
  }
  EXPECT_EQ(row, bias.size());
}

std::uint64_t summary_count(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return 0;
  return std::stoull(text.substr(at + label.size()));
}

// A receiver started after the unit: what it never saw is counted from the unit's sample_seq, which
// starts at 0 at boot.
TEST(ToolsRecv, AStreamJoinedLateSaysHowManySamplesCameBeforeIt) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(1000, 3);
  std::vector<std::uint8_t> bytes;
  std::size_t raw_skipped = 0;
  for (const EncodedFrame& f : s.frames) {
    if (f.message_id == mav::msg::DriftlessRawSample::info.id && f.index_in_kind < 120) {
      ++raw_skipped;
      continue;
    }
    if (raw_skipped < 120) continue;  // everything before the 121st raw sample is lost
    bytes.insert(bytes.end(), f.bytes.begin(), f.bytes.end());
  }
  const fs::path capture = dir / "late.bin";
  std::ofstream(capture, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(capture) + " --out " + quoted(dir / "run"), dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string summary = read_text(dir / "stdout.txt");
  EXPECT_EQ(summary_count(summary, "raw samples before the first one"), 120u) << summary;
  EXPECT_EQ(summary_count(summary, "raw samples missing (sample_seq)"), 0u) << summary;
}

// A file with no frame of ours is refused, and leaves no empty recording behind; a folder that
// was there before stays, with what else it held.
TEST(ToolsRecv, RefusedInputLeavesNoEmptyOutputs) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "notes.txt") << "not a MAVLink stream, just text\n";
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "notes.txt") + " --out " + quoted(dir / "run") + " --tlog " +
                         quoted(dir / "copy.tlog"), dir),
            1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("no MAVLink 2 frame"), std::string::npos);
  EXPECT_NE(read_text(dir / "stdout.txt").find("written: nothing (no frame received)"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "run"));
  EXPECT_FALSE(fs::exists(dir / "copy.tlog"));

  fs::create_directories(dir / "kept");
  std::ofstream(dir / "kept" / "mine.txt") << "x";
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "notes.txt") + " --out " + quoted(dir / "kept"), dir), 1);
  EXPECT_TRUE(fs::exists(dir / "kept" / "mine.txt"));
  EXPECT_FALSE(fs::exists(dir / "kept" / "corrected.csv"));
}

// A unit that cannot start sends its reason every second (HEARTBEAT critical, STATUSTEXT in
// chunks) and no samples: recv shows each text once as it comes and lists it with how often.
TEST(ToolsRecv, TheUnitsTextsAreShownOnceEachAndListedWithHowOftenTheyCame) {
  const fs::path dir = scratch_dir();
  const std::string why =
      "sensor 2 (MPU6050 at I2C address 0x69) did not start: no answer (WHO_AM_I read 0x00, expected 0x68). Check its "
      "wiring and power, that AD0 is high for this address, and imu.address2 in the configuration.";
  mav::Encoder unit(1, 200);
  std::vector<std::uint8_t> bytes;
  const auto send = [&](const auto& message) {
    std::array<std::uint8_t, mav::max_frame_length_v2> frame{};
    const std::size_t n = unit.encode(message, frame);
    bytes.insert(bytes.end(), frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(n));
  };
  for (std::uint16_t attempt = 1; attempt <= 3; ++attempt) {
    mav::msg::Heartbeat heartbeat;
    heartbeat.system_status = static_cast<std::uint8_t>(mav::MavState::critical);
    send(heartbeat);
    mav::status_text_chunks(mav::MavSeverity::critical, why, attempt, send);
  }
  mav::status_text_chunks(mav::MavSeverity::warning, "a second, short text", 0, send);
  mav::status_text_chunks(mav::MavSeverity::info, "\x1b[2Jcleared?", 0, send);  // no escape reaches the terminal
  write_bytes(dir / "no_start.bin", bytes);
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "no_start.bin") + " --out " + quoted(dir / "run"), dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string said = read_text(dir / "stderr.txt");
  const std::string shown = "driftless-recv: the unit says (critical): " + why + "\n";
  ASSERT_NE(said.find(shown), std::string::npos) << said;
  EXPECT_EQ(said.find(shown, said.find(shown) + 1), std::string::npos) << "shown more than once: " << said;
  EXPECT_NE(said.find("driftless-recv: the unit says (warning): a second, short text\n"), std::string::npos) << said;
  const std::string summary = read_text(dir / "stdout.txt");
  EXPECT_NE(summary.find("    critical, 3 x: " + why + "\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("    warning, 1 x: a second, short text\n"), std::string::npos) << summary;
  EXPECT_NE(said.find("driftless-recv: the unit says (info): ?[2Jcleared?\n"), std::string::npos) << said;
  EXPECT_EQ(said.find('\x1b'), std::string::npos) << said;
}

// A stream that lost its tail says where it ends (the last raw sample by sample_seq and time) and
// what the unit itself could not send, from its latest status.
TEST(ToolsRecv, AStreamCutShortSaysWhereItEndsAndWhatTheUnitDropped) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(1000, 3);
  std::vector<std::uint8_t> bytes;
  for (const EncodedFrame& f : s.frames) {
    if (f.message_id == mav::msg::DriftlessRawSample::info.id && f.index_in_kind >= 700) break;  // the tail is lost
    bytes.insert(bytes.end(), f.bytes.begin(), f.bytes.end());
  }
  write_bytes(dir / "cut.bin", bytes);
  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "cut.bin"), dir), 0) << read_text(dir / "stderr.txt");
  const std::string summary = read_text(dir / "stdout.txt");
  EXPECT_EQ(summary_count(summary, "last raw sample (t = " + fmt::format("{:.3f}", static_cast<double>(s.raw[699].time_usec) / 1e6) +
                                       " s)"),
            s.raw[699].sample_seq)
      << summary;
  EXPECT_NE(summary.find("frames the unit could not send"), std::string::npos) << summary;
}

TEST(ToolsRecv, CorruptedStreamKeepsEveryIntactFrameAndNoFalseOne) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(2000, 7);
  Lcg rng(99);
  Kept kept = all_kept(s, true);
  std::vector<std::uint8_t> bytes;
  std::size_t damaged = 0;
  for (const EncodedFrame& f : s.frames) {
    const double u = rng.uniform() + 0.5;
    std::vector<std::uint8_t> b = f.bytes;
    if (u < 0.05) {  // one byte flipped anywhere
      const auto at = static_cast<std::size_t>((rng.uniform() + 0.5) * static_cast<double>(b.size()));
      b[at] ^= static_cast<std::uint8_t>(1 + static_cast<int>((rng.uniform() + 0.5) * 254.0));
      mark(kept, f, false);
      ++damaged;
    } else if (u < 0.10) {  // cut short
      b.resize(1 + static_cast<std::size_t>((rng.uniform() + 0.5) * static_cast<double>(b.size() - 2)));
      mark(kept, f, false);
      ++damaged;
    } else if (u < 0.15) {  // intact, after line noise that includes start bytes
      const int n = 1 + static_cast<int>((rng.uniform() + 0.5) * 30.0);
      for (int i = 0; i < n; ++i) bytes.push_back(i % 7 == 0 ? 0xFD : static_cast<std::uint8_t>((rng.uniform() + 0.5) * 255.0));
    }
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  ASSERT_GT(damaged, 300u);
  const fs::path capture = dir / "capture.bin";
  std::ofstream(capture, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));

  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(capture) + " --out " + quoted(dir / "run"), dir), 0)
      << read_text(dir / "stderr.txt");
  expect_rows_are_kept_messages(dir / "run", s, kept);
  const std::string summary = read_text(dir / "stdout.txt");
  EXPECT_GT(summary_count(summary, "CRC errors"), 100u) << summary;
  EXPECT_GT(summary_count(summary, "bytes dropped"), 1000u) << summary;
  EXPECT_GT(summary_count(summary, "sequence gaps (frames lost)"), 100u) << summary;
  EXPECT_NE(summary.find("HIGHRES_IMU"), std::string::npos);
}

TEST(ToolsRecv, TruncatedTlogGivesEveryCompleteRecordAndSaysWhere) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(400, 3);
  std::vector<std::size_t> offsets;
  std::vector<std::uint8_t> bytes = tlog_bytes(s, &offsets);
  const std::size_t cut_record = s.frames.size() - 5;
  bytes.resize(offsets[cut_record] + 8 + 17);  // inside the frame of that record
  write_bytes(dir / "cut.tlog", bytes);

  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "cut.tlog") + " --out " + quoted(dir / "run") + " --tlog " +
                         quoted(dir / "copy.tlog"), dir), 0)
      << read_text(dir / "stderr.txt");
  Kept kept = all_kept(s, true);
  for (std::size_t i = cut_record; i < s.frames.size(); ++i) mark(kept, s.frames[i], false);
  expect_rows_are_kept_messages(dir / "run", s, kept);
  EXPECT_NE(read_text(dir / "stderr.txt").find("truncated at byte"), std::string::npos) << read_text(dir / "stderr.txt");
  // The copy holds exactly the complete records, byte for byte (timestamps included).
  const std::string expected(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(offsets[cut_record]));
  EXPECT_TRUE(read_text(dir / "copy.tlog") == expected);
}

// Before the fix every record after the damaged one was re-stamped with the wall clock.
TEST(ToolsRecv, TlogDamagedInTheMiddleSkipsTheRecordAndLaterRecordsKeepTheirStamps) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(400, 4);
  std::vector<std::size_t> offsets;
  std::vector<std::uint8_t> bytes = tlog_bytes(s, &offsets);
  const std::size_t damaged = s.frames.size() / 2;
  bytes[offsets[damaged] + 8 + 1] = static_cast<std::uint8_t>(bytes[offsets[damaged] + 8 + 1] + 40);  // its length byte
  write_bytes(dir / "damaged.tlog", bytes);

  ASSERT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "damaged.tlog") + " --out " + quoted(dir / "run") + " --tlog " +
                         quoted(dir / "copy.tlog"), dir), 0)
      << read_text(dir / "stderr.txt");
  Kept kept = all_kept(s, true);
  mark(kept, s.frames[damaged], false);
  expect_rows_are_kept_messages(dir / "run", s, kept);
  const std::string warnings = read_text(dir / "stderr.txt");
  EXPECT_NE(warnings.find("1 damaged record"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("byte " + std::to_string(offsets[damaged])), std::string::npos) << warnings;
  // The copy is the original without the damaged record, stamps included.
  std::string expected(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(offsets[damaged]));
  expected.append(bytes.begin() + static_cast<std::ptrdiff_t>(offsets[damaged + 1]), bytes.end());
  EXPECT_TRUE(read_text(dir / "copy.tlog") == expected);
}

TEST(ToolsRecv, MissingSourceIsAnErrorNamingIt) {
  const fs::path dir = scratch_dir();
  EXPECT_EQ(run_tool(DRIFTLESS_RECV_EXE " " + quoted(dir / "nope.tlog"), dir), 1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("nope.tlog"), std::string::npos);
}

TEST(ToolsRecv, LivePseudoTerminalEndsWhenTheSenderGoesQuiet) {
  const fs::path dir = scratch_dir();
  std::string error;
  auto pty = hal::posix::SerialPort::open_pty(error);
  ASSERT_NE(pty, nullptr) << error;
  const SyntheticStream s = make_stream(600, 5);
  int status = -1;
  std::thread receiver([&] {
    status = run_tool(DRIFTLESS_RECV_EXE " " + pty->slave_path() + " --idle-timeout 0.7 --out " + quoted(dir / "run"), dir);
  });
  // The receiver flushes the port when it opens it; give it time to attach before sending.
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  for (const EncodedFrame& f : s.frames) {
    std::size_t sent = 0;
    while (sent < f.bytes.size()) {
      const auto r = pty->write(std::span<const std::uint8_t>(f.bytes).subspan(sent));
      if (r.status == hal::StreamResult::Status::ok) sent += r.bytes;
      if (sent < f.bytes.size()) pty->wait_writable(100);
    }
  }
  receiver.join();
  ASSERT_EQ(status, 0) << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stdout.txt").find("went quiet"), std::string::npos) << read_text(dir / "stdout.txt");
  // Whatever arrived after the receiver attached is complete and exact, to the last sample.
  const auto corrected = run::read_corrected_file(dir / "run" / "corrected.csv");
  ASSERT_GT(corrected.size(), s.highres.size() / 2);
  const std::size_t first = s.highres.size() - corrected.size();
  for (std::size_t i = 0; i < corrected.size(); ++i) {
    ASSERT_EQ(corrected[i].t_s, static_cast<double>(s.highres[first + i].time_usec) / 1e6);
    EXPECT_EQ(corrected[i].gyro_radps[1], static_cast<double>(s.highres[first + i].ygyro));
  }
}

}  // namespace
}  // namespace driftless::tools_test

// driftless-replay: bit-identical to the unit on the same raw samples (the real firmware program
// and a synthetic stream built the same way), and bad CSV rows reported by line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "driftless/estimator/geometry.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/recording/tlog.hpp"
#include "driftless/runfiles/mavlink_rows.hpp"
#include "driftless/runfiles/recorded_stream.hpp"
#include "driftless/runfiles/run_readers.hpp"
#include "driftless/recording/run_writers.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

struct UnitMessages {
  std::vector<mav::msg::HighresImu> highres;
  std::vector<mav::msg::DriftlessRawSample> raw;
  std::vector<mav::msg::DriftlessBias> bias;
};

UnitMessages read_messages(const fs::path& tlog) {
  UnitMessages m;
  run::read_recording(tlog, [&m](const mav::Frame& f, std::uint64_t) {
    if (auto x = mav::decode<mav::msg::HighresImu>(f)) m.highres.push_back(*x);
    if (auto x = mav::decode<mav::msg::DriftlessRawSample>(f)) m.raw.push_back(*x);
    if (auto x = mav::decode<mav::msg::DriftlessBias>(f)) m.bias.push_back(*x);
  });
  return m;
}

float f(double x) { return static_cast<float>(x); }

// float(replay value) must equal the unit's message value, for every row.
void expect_replay_matches_unit(const fs::path& out, const UnitMessages& unit) {
  const auto corrected = run::read_corrected_file(out / "corrected.csv");
  ASSERT_EQ(corrected.size(), unit.highres.size());
  ASSERT_EQ(unit.raw.size(), unit.highres.size());
  for (std::size_t k = 0; k < corrected.size(); ++k) {
    const auto& r = corrected[k];
    const auto& m = unit.highres[k];
    ASSERT_EQ(r.t_s, static_cast<double>(m.time_usec) / 1e6);
    ASSERT_EQ(f(r.gyro_radps[0]), m.xgyro) << "sample " << k;
    ASSERT_EQ(f(r.gyro_radps[1]), m.ygyro) << "sample " << k;
    ASSERT_EQ(f(r.gyro_radps[2]), m.zgyro) << "sample " << k;
    ASSERT_EQ(f(r.accel_mps2[0]), m.xacc) << "sample " << k;
    ASSERT_EQ(f(r.accel_mps2[1]), m.yacc) << "sample " << k;
    ASSERT_EQ(f(r.accel_mps2[2]), m.zacc) << "sample " << k;
    ASSERT_EQ(r.flags, unit.raw[k].output_flags) << "sample " << k;
  }
  const auto bias = run::read_bias_file(out / "bias.csv");
  ASSERT_EQ(bias.size(), unit.bias.size());
  ASSERT_GT(bias.size(), 10u);
  for (std::size_t k = 0; k < bias.size(); ++k) {
    const run::BiasRow expected = run::bias_row(unit.bias[k]);
    const auto& r = bias[k];
    ASSERT_EQ(r.t_s, expected.t_s) << "bias row " << k;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t a = 0; a < 3; ++a) {
        ASSERT_EQ(f(r.gyro_bias_radps[i][a]), f(expected.gyro_bias_radps[i][a])) << "bias row " << k;
        ASSERT_EQ(f(r.accel_bias_mps2[i][a]), f(expected.accel_bias_mps2[i][a])) << "bias row " << k;
        ASSERT_EQ(f(r.gyro_sigma_radps[i][a]), f(expected.gyro_sigma_radps[i][a])) << "bias row " << k;
        ASSERT_EQ(f(r.accel_sigma_mps2[i][a]), f(expected.accel_sigma_mps2[i][a])) << "bias row " << k;
      }
    }
  }
}

TEST(ToolsReplay, BitIdenticalToTheFirmwareOnItsOwnRecording) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --scenario lab --uncalibrated --duration 60 --seed 3 --serial none --record " +
                         quoted(dir / "X.tlog"), dir), 0)
      << read_text(dir / "stderr.txt");
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "X.tlog") + " --out " + quoted(dir / "replay"), dir), 0)
      << read_text(dir / "stderr.txt");
  const UnitMessages unit = read_messages(dir / "X.tlog");
  ASSERT_GT(unit.highres.size(), 11000u);
  expect_replay_matches_unit(dir / "replay", unit);
  // The raw.csv it writes replays to the same result again.
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "replay" / "raw.csv") + " --out " + quoted(dir / "again"), dir), 0)
      << read_text(dir / "stderr.txt");
  expect_replay_matches_unit(dir / "again", unit);
}

TEST(ToolsReplay, BitIdenticalToACalibratedFirmwareWithTheSameCalibration) {
  const fs::path dir = scratch_dir();
  std::string error;
  ASSERT_TRUE(fw::write_calibration_file((dir / "cal.toml").string(), test_calibration(), error)) << error;
  ASSERT_EQ(run_tool(DRIFTLESS_FIRMWARE_EXE " --scenario lab --calibration " + quoted(dir / "cal.toml") +
                         " --duration 60 --seed 5 --serial none --record " + quoted(dir / "X.tlog"), dir), 0)
      << read_text(dir / "stderr.txt");
  const UnitMessages unit = read_messages(dir / "X.tlog");
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --calibration " + quoted(dir / "cal.toml") + " " + quoted(dir / "X.tlog") + " --out " +
                         quoted(dir / "replay"), dir), 0)
      << read_text(dir / "stderr.txt");
  expect_replay_matches_unit(dir / "replay", unit);
  // Without it the replay is not the unit's output: the calibration really is applied.
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "X.tlog") + " --out " + quoted(dir / "plain"), dir), 0);
  EXPECT_NE(read_text(dir / "stderr.txt").find("the unit ran with calibration"), std::string::npos) << read_text(dir / "stderr.txt");
  const auto plain = run::read_corrected_file(dir / "plain" / "corrected.csv");
  ASSERT_EQ(plain.size(), unit.highres.size());
  EXPECT_NE(f(plain.back().accel_mps2[1]), unit.highres.back().yacc);
  // Neither a calibration nor permission to run without one: refused.
  EXPECT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " " + quoted(dir / "X.tlog") + " --out " + quoted(dir / "none"), dir), 2);
}

TEST(ToolsReplay, BitIdenticalOnASyntheticUnitStream) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(3000, 11);
  {
    std::ofstream out(dir / "synthetic.tlog", std::ios::binary);
    mav::TlogWriter writer(out);
    for (const auto& frame : s.frames) writer.write(1, frame.bytes);
  }
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "synthetic.tlog") + " --out " + quoted(dir / "replay"), dir), 0)
      << read_text(dir / "stderr.txt");
  expect_replay_matches_unit(dir / "replay", UnitMessages{s.highres, s.raw, s.bias});
}

TEST(ToolsReplay, BiasEveryOverridesTheConfiguredRate) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(1000, 12);
  {
    std::ofstream out(dir / "s.tlog", std::ios::binary);
    mav::TlogWriter writer(out);
    for (const auto& frame : s.frames) writer.write(1, frame.bytes);
  }
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "s.tlog") + " --bias-every 7 --out " + quoted(dir / "r"), dir), 0);
  const auto bias = run::read_bias_file(dir / "r" / "bias.csv");
  ASSERT_EQ(bias.size(), 1000u / 7u);
  EXPECT_EQ(bias[0].t_s, static_cast<double>(s.raw[6].time_usec) / 1e6);
}

// A frame can pass its CRC and still carry a sample no sensor made: skipped, counted and said.
TEST(ToolsReplay, ADamagedRecordedSampleIsSkippedAndReported) {
  const fs::path dir = scratch_dir();
  SyntheticStream s = make_stream(1000, 13);
  mav::Encoder encoder(1, 200);
  for (auto& frame : s.frames) {
    if (frame.message_id != mav::msg::DriftlessRawSample::info.id || frame.index_in_kind != 500) continue;
    mav::msg::DriftlessRawSample damaged = s.raw[500];
    damaged.gyro1[1] = std::numeric_limits<float>::infinity();
    std::array<std::uint8_t, mav::max_frame_length_v2> buffer{};
    const std::size_t n = encoder.encode(damaged, buffer);
    frame.bytes.assign(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n));
  }
  {
    std::ofstream out(dir / "s.tlog", std::ios::binary);
    mav::TlogWriter writer(out);
    for (const auto& frame : s.frames) writer.write(1, frame.bytes);
  }
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "s.tlog") + " --out " + quoted(dir / "r"), dir), 0)
      << read_text(dir / "stderr.txt");
  const std::string err = read_text(dir / "stderr.txt");
  EXPECT_NE(err.find("skipped 1 damaged samples"), std::string::npos) << err;
  EXPECT_NE(err.find("sample 500: g1_y"), std::string::npos) << err;
  const auto corrected = run::read_corrected_file(dir / "r" / "corrected.csv");
  ASSERT_EQ(corrected.size(), 999u);
  for (const auto& row : corrected) ASSERT_TRUE(std::isfinite(row.gyro_radps[1])) << row.t_s;
}

fs::path raw_csv_with_bad_cell(const fs::path& dir, std::size_t rows, std::size_t bad_row) {
  const SyntheticStream s = make_stream(rows, 13);
  const fs::path path = dir / "raw.csv";
  {
    run::RawWriter writer(path);
    for (const auto& m : s.raw) writer.write(run::raw_row(m));
    writer.close();
  }
  // Replace the g2_y cell (field 11) of data row `bad_row` (file line bad_row + 2).
  std::ifstream in(path);
  std::string text, line;
  for (std::size_t n = 0; std::getline(in, line); ++n) {
    if (n == bad_row + 1) {
      std::size_t at = 0;
      for (int comma = 0; comma < 10; ++comma) at = line.find(',', at) + 1;
      line = line.substr(0, at) + "0.0x1" + line.substr(line.find(',', at));
    }
    text += line + "\n";
  }
  in.close();
  std::ofstream(path) << text;
  return path;
}

TEST(ToolsReplay, BadCsvRowIsAnErrorNamingLineAndColumn) {
  const fs::path dir = scratch_dir();
  const fs::path input = raw_csv_with_bad_cell(dir, 300, 41);
  EXPECT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(input) + " --out " + quoted(dir / "r"), dir), 1);
  const std::string err = read_text(dir / "stderr.txt");
  EXPECT_NE(err.find("raw.csv:43: column 'g2_y' (field 11): not a number '0.0x1'"), std::string::npos) << err;
  // A refused input leaves no partial replay behind; a folder that was there keeps what else it holds.
  EXPECT_FALSE(fs::exists(dir / "r"));
  fs::create_directories(dir / "kept");
  std::ofstream(dir / "kept" / "mine.txt") << "x";
  EXPECT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(input) + " --out " + quoted(dir / "kept"), dir), 1);
  EXPECT_TRUE(fs::exists(dir / "kept" / "mine.txt"));
  EXPECT_FALSE(fs::exists(dir / "kept" / "corrected.csv"));
  EXPECT_FALSE(fs::exists(dir / "kept" / "bias.csv"));
}

TEST(ToolsReplay, SkipBadRowsSkipsAndCountsThem) {
  const fs::path dir = scratch_dir();
  const fs::path input = raw_csv_with_bad_cell(dir, 300, 41);
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(input) + " --skip-bad-rows --out " + quoted(dir / "r"), dir), 0)
      << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stderr.txt").find("skipped 1 bad rows"), std::string::npos);
  EXPECT_NE(read_text(dir / "stderr.txt").find("raw.csv:43"), std::string::npos);
  EXPECT_EQ(run::read_corrected_file(dir / "r" / "corrected.csv").size(), 299u);
}

// Rows out of order stop the replay at the first, by line; a replay that never saw the servos
// move says that its output is not bias-corrected.
TEST(ToolsReplay, RowsOutOfOrderAreRefusedAndAStillScheduleIsSaid) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(3000, 14);  // 15 s: past the first dwell
  std::vector<run::RawRow> rows;
  for (const auto& m : s.raw) rows.push_back(run::raw_row(m));
  const auto write = [&](const fs::path& path, const std::vector<run::RawRow>& table) {
    run::RawWriter writer(path);
    for (const auto& row : table) writer.write(row);
    writer.close();
  };
  std::vector<run::RawRow> swapped = rows;
  std::swap(swapped[100], swapped[101]);
  write(dir / "swapped.csv", swapped);
  EXPECT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "swapped.csv") + " --out " + quoted(dir / "r1"), dir), 1);
  EXPECT_NE(read_text(dir / "stderr.txt").find("swapped.csv:103: column 't_s' (field 1): time does not advance"), std::string::npos)
      << read_text(dir / "stderr.txt");

  std::vector<run::RawRow> still = rows;
  for (auto& row : still) row.command_rad = rows.front().command_rad;
  write(dir / "still.csv", still);
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "still.csv") + " --out " + quoted(dir / "r2"), dir), 0)
      << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stderr.txt").find("cmd1 and cmd2 never change in 3000 samples"), std::string::npos)
      << read_text(dir / "stderr.txt");
  // The schedule of the synthetic stream does move: no such warning there.
  write(dir / "moving.csv", rows);
  ASSERT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "moving.csv") + " --out " + quoted(dir / "r3"), dir), 0);
  EXPECT_EQ(read_text(dir / "stderr.txt").find("never change"), std::string::npos) << read_text(dir / "stderr.txt");
}

TEST(ToolsReplay, SettleTimeShorterThanTheTransitIsRefused) {
  const fs::path dir = scratch_dir();
  const fs::path input = raw_csv_with_bad_cell(dir, 50, 10);
  EXPECT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(input) + " --settle-s 0.1 --out " + quoted(dir / "r"), dir), 2);
  EXPECT_NE(read_text(dir / "stderr.txt").find("schedule.settle_s"), std::string::npos) << read_text(dir / "stderr.txt");
}

TEST(ToolsReplay, LongerSettleTimeUpdatesTheFilterOnFewerSamples) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(3000, 14);
  {
    run::RawWriter writer(dir / "raw.csv");
    for (const auto& m : s.raw) writer.write(run::raw_row(m));
    writer.close();
  }
  const auto updated = [&](const std::string& extra, const std::string& name) {
    EXPECT_EQ(run_tool(DRIFTLESS_REPLAY_EXE " --uncalibrated " + quoted(dir / "raw.csv") + extra + " --out " + quoted(dir / name), dir), 0);
    std::size_t n = 0;
    for (const auto& r : run::read_corrected_file(dir / name / "corrected.csv")) n += (r.flags & 4u) != 0 ? 1 : 0;
    return n;
  };
  // 15 s, dwell 5 s: settled time per dwell is dwell - settle_s, once the start-up settle is over.
  const std::size_t normal = updated("", "normal");
  const std::size_t slow = updated(" --settle-s 2.5", "slow");
  EXPECT_GT(normal, slow + 400u);
}

}  // namespace
}  // namespace driftless::tools_test

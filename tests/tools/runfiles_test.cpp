// The run-file library: files read back bit-exact, columns named as specified, and the pairing of
// HIGHRES_IMU with the flags of its raw sample.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

#include "driftless/runfiles/mavlink_rows.hpp"
#include "driftless/runfiles/raw_row_check.hpp"
#include "driftless/runfiles/recorded_stream.hpp"
#include "driftless/runfiles/run_readers.hpp"
#include "driftless/recording/run_writers.hpp"
#include "driftless/runfiles/stream_rows.hpp"
#include "tools_test_support.hpp"

namespace driftless::tools_test {
namespace {

TEST(ToolsRunfiles, HeadersAreExactlyTheSpecifiedColumns) {
  const fs::path dir = scratch_dir();
  { run::CorrectedWriter(dir / "c.csv").close(); }
  { run::BiasWriter(dir / "b.csv").close(); }
  { run::RawWriter(dir / "r.csv").close(); }
  const auto first_line = [](const fs::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    return line;
  };
  EXPECT_EQ(first_line(dir / "c.csv"), "t_s,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,flags");
  EXPECT_EQ(first_line(dir / "b.csv"),
            "t_s,bg1_x,bg1_y,bg1_z,bg2_x,bg2_y,bg2_z,ba1_x,ba1_y,ba1_z,ba2_x,ba2_y,ba2_z,sbg1_x,sbg1_y,sbg1_z,sbg2_x,"
            "sbg2_y,sbg2_z,sba1_x,sba1_y,sba1_z,sba2_x,sba2_y,sba2_z");
  EXPECT_EQ(first_line(dir / "r.csv"),
            "t_s,cmd1,cmd2,g1_x,g1_y,g1_z,a1_x,a1_y,a1_z,g2_x,g2_y,g2_z,a2_x,a2_y,a2_z,temp1,temp2,sensor2_offset_s");
  { run::StatusWriter(dir / "s.csv").close(); }
  EXPECT_EQ(first_line(dir / "s.csv"),
            "t_s,schedule_state,output_flags,calibration_id,rotation_enabled,servos_held_out,gyro_updates,accel_updates,"
            "gyro_rejected,accel_rejected,pairing_drops,tx_frames_dropped,i2c_errors1,i2c_errors2,sensor_resets1,"
            "sensor_resets2,data_ready_timeouts,data_ready_spurious,clock_steps,samples_timed_by_read1,samples_timed_by_read2");
  // truth.csv: the 23 columns of old files, then the filters' truth at the end.
  { run::TruthWriter(dir / "t.csv").close(); }
  EXPECT_EQ(first_line(dir / "t.csv"),
            "t_s,omega_x,omega_y,omega_z,f_x,f_y,f_z,theta1,theta2,bg1_x,bg1_y,bg1_z,bg2_x,bg2_y,bg2_z,ba1_x,ba1_y,ba1_z,"
            "ba2_x,ba2_y,ba2_z,temp1,temp2,bg1_filter_x,bg1_filter_y,bg1_filter_z,bg2_filter_x,bg2_filter_y,bg2_filter_z,"
            "ba1_filter_x,ba1_filter_y,ba1_filter_z,ba2_filter_x,ba2_filter_y,ba2_filter_z");
}

// A truth.csv from before the filter columns still reads (they come back NaN); in a new one they
// may be NaN (a servo moving) and read back bit-exact otherwise, while the other columns stay finite.
TEST(ToolsRunfiles, TruthFilterColumnsAreOptionalAndMayBeUnknown) {
  const fs::path dir = scratch_dir();
  std::string old_header = "t_s,omega_x,omega_y,omega_z,f_x,f_y,f_z,theta1,theta2";
  for (const char* name : {"bg1", "bg2", "ba1", "ba2"}) {
    for (const char* axis : {"_x", "_y", "_z"}) old_header += std::string(",") + name + axis;
  }
  old_header += ",temp1,temp2";
  {
    std::ofstream old(dir / "old.csv");
    old << old_header << "\n";
    for (int r = 0; r < 2; ++r) {
      old << r;
      for (int c = 1; c < 23; ++c) old << "," << 0.5 * c;
      old << "\n";
    }
  }
  const std::vector<run::TruthRow> old_rows = run::read_truth_file(dir / "old.csv");
  ASSERT_EQ(old_rows.size(), 2u);
  EXPECT_EQ(old_rows[1].temp_c[1], 11.0);
  EXPECT_TRUE(std::isnan(old_rows[1].filter_gyro_bias_radps[0][0]));

  run::TruthRow known;
  known.t_s = 1.0;
  known.filter_gyro_bias_radps = {{{1e-3, -2e-3, 3e-3}, {4e-3, 5e-3, -6e-3}}};
  known.filter_accel_bias_mps2 = {{{0.1, 0.2, 0.3}, {-0.4, 0.5, 0.6}}};
  run::TruthRow moving;  // filter fields left unknown
  moving.t_s = 2.0;
  {
    run::TruthWriter writer(dir / "new.csv");
    writer.write(known);
    writer.write(moving);
    writer.close();
  }
  const std::vector<run::TruthRow> rows = run::read_truth_file(dir / "new.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].filter_gyro_bias_radps, known.filter_gyro_bias_radps);
  EXPECT_EQ(rows[0].filter_accel_bias_mps2, known.filter_accel_bias_mps2);
  EXPECT_TRUE(std::isnan(rows[1].filter_accel_bias_mps2[1][2]));

  run::TruthRow broken = known;
  broken.omega_radps[1] = std::numeric_limits<double>::quiet_NaN();
  {
    run::TruthWriter writer(dir / "broken.csv");
    writer.write(broken);
    writer.close();
  }
  try {
    run::read_truth_file(dir / "broken.csv");
    FAIL() << "a NaN true rate was read";
  } catch (const csv::CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("omega_y"), std::string::npos) << e.what();
  }
}

// A replay of a real part's recording (driftless-pair-recording) knows the motion, not the
// sensors' biases: those columns may be NaN, an infinite one never.
TEST(ToolsRunfiles, TruthBiasesMayBeUnknown) {
  const fs::path dir = scratch_dir();
  run::TruthRow row;
  row.t_s = 1.0;
  row.force_mps2 = {0.0, 0.0, 9.80665};
  row.gyro_bias_radps = run::TruthRow::kUnknown;
  row.accel_bias_mps2 = run::TruthRow::kUnknown;
  run::TruthRow infinite = row;
  infinite.t_s = 2.0;
  infinite.accel_bias_mps2[1][0] = std::numeric_limits<double>::infinity();
  {
    run::TruthWriter writer(dir / "unknown.csv");
    writer.write(row);
    writer.close();
    run::TruthWriter bad(dir / "infinite.csv");
    bad.write(infinite);
    bad.close();
  }
  const std::vector<run::TruthRow> rows = run::read_truth_file(dir / "unknown.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(std::isnan(rows[0].gyro_bias_radps[1][2]));
  EXPECT_EQ(rows[0].force_mps2[2], 9.80665);
  EXPECT_THROW(run::read_truth_file(dir / "infinite.csv"), csv::CsvError);
}

TEST(ToolsRunfiles, RowsReadBackBitExact) {
  const fs::path dir = scratch_dir();
  const SyntheticStream s = make_stream(300, 21);
  {
    run::RawWriter raw(dir / "raw.csv");
    run::BiasWriter bias(dir / "bias.csv");
    for (const auto& m : s.raw) raw.write(run::raw_row(m));
    for (const auto& m : s.bias) bias.write(run::bias_row(m));
    raw.close();
    bias.close();
  }
  const auto raw = run::read_raw_file(dir / "raw.csv");
  ASSERT_EQ(raw.size(), s.raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const run::RawRow expected = run::raw_row(s.raw[k]);
    ASSERT_EQ(raw[k].t_s, expected.t_s);
    ASSERT_EQ(raw[k].gyro_radps, expected.gyro_radps);
    ASSERT_EQ(raw[k].accel_mps2, expected.accel_mps2);
    ASSERT_EQ(raw[k].command_rad, expected.command_rad);
    ASSERT_EQ(raw[k].temp_c, expected.temp_c);
    ASSERT_EQ(raw[k].sensor2_offset_s, expected.sensor2_offset_s);
  }
  EXPECT_EQ(raw[5].sensor2_offset_s, static_cast<double>(s.raw[5].sensor2_offset) / 1e6);
  EXPECT_NE(raw[5].sensor2_offset_s, 0.0);
  const auto bias = run::read_bias_file(dir / "bias.csv");
  ASSERT_EQ(bias.size(), s.bias.size());
  EXPECT_EQ(bias.back().gyro_sigma_radps, run::bias_row(s.bias.back()).gyro_sigma_radps);
  // A µs stamp becomes seconds that read back to the very double time_usec / 1e6.
  EXPECT_EQ(raw[17].t_s, static_cast<double>(s.raw[17].time_usec) / 1e6);

  // status.csv: every field of DRIFTLESS_STATUS it carries, whole numbers up to 32 bits.
  mav::msg::DriftlessStatus m = s.status.back();
  m.calibration_id = 0xfedcba98u;
  m.schedule_state = 3;
  m.rotation_enabled = 1;
  m.servos_held_out = 2;
  m.gyro_updates = 4000000000u;
  m.i2c_errors = {7, 8};
  m.sensor_resets = {1, 0};
  m.tx_frames_dropped = 12;
  m.data_ready_timeouts = 66;
  m.data_ready_spurious = 5;
  m.clock_steps = 2;
  m.samples_timed_by_read = {4294967295u, 201};
  {
    run::StatusWriter status(dir / "status.csv");
    status.write(run::status_row(m));
    status.close();
  }
  const auto status = run::read_status_file(dir / "status.csv");
  ASSERT_EQ(status.size(), 1u);
  const run::StatusRow expected = run::status_row(m);
  EXPECT_EQ(status[0].t_s, expected.t_s);
  EXPECT_EQ(status[0].calibration_id, 0xfedcba98u);
  EXPECT_EQ(status[0].schedule_state, 3);
  EXPECT_TRUE(status[0].rotation_enabled);
  EXPECT_EQ(status[0].servos_held_out, 2);
  EXPECT_EQ(status[0].gyro_updates, 4000000000u);
  EXPECT_EQ(status[0].output_flags, m.output_flags);
  EXPECT_EQ(status[0].i2c_errors, (std::array<std::uint32_t, 2>{7, 8}));
  EXPECT_EQ(status[0].sensor_resets, (std::array<std::uint32_t, 2>{1, 0}));
  EXPECT_EQ(status[0].tx_frames_dropped, 12u);
  EXPECT_EQ(status[0].data_ready_timeouts, 66u);
  EXPECT_EQ(status[0].data_ready_spurious, 5u);
  EXPECT_EQ(status[0].clock_steps, 2u);
  EXPECT_EQ(status[0].samples_timed_by_read, (std::array<std::uint32_t, 2>{4294967295u, 201}));
}

TEST(ToolsRunfiles, AStatusFileFromBeforeTheDataReadyColumnsReadsThemAsZero) {
  const fs::path dir = scratch_dir();
  {
    std::ofstream out(dir / "status.csv");
    out << "t_s,schedule_state,output_flags,calibration_id,rotation_enabled,servos_held_out,gyro_updates,accel_updates,"
           "gyro_rejected,accel_rejected,pairing_drops,tx_frames_dropped,i2c_errors1,i2c_errors2,sensor_resets1,"
           "sensor_resets2\n"
           "1,2,7,0,1,0,100,90,1,0,0,0,3,0,0,1\n";
  }
  const auto status = run::read_status_file(dir / "status.csv");
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].i2c_errors[0], 3u);
  EXPECT_EQ(status[0].sensor_resets[1], 1u);
  EXPECT_EQ(status[0].data_ready_timeouts, 0u);
  EXPECT_EQ(status[0].samples_timed_by_read, (std::array<std::uint32_t, 2>{0, 0}));
}

class CollectingSink final : public run::RowSink {
 public:
  void corrected(const run::CorrectedRow& row) override { corrected_rows.push_back(row); }
  void bias(const run::BiasRow& row) override { bias_rows.push_back(row); }
  void raw(const run::RawRow& row) override { raw_rows.push_back(row); }
  std::vector<run::CorrectedRow> corrected_rows;
  std::vector<run::BiasRow> bias_rows;
  std::vector<run::RawRow> raw_rows;
};

mav::Frame frame_of(const std::vector<std::uint8_t>& bytes) {
  mav::Parser parser;
  mav::Frame out{};
  parser.feed(bytes, [&out](const mav::Frame& f) { out = f; });
  return out;
}

TEST(ToolsRunfiles, CorrectedFlagsComeFromTheSameSampleOrElseTheLatestStatus) {
  const SyntheticStream s = make_stream(450, 22);
  CollectingSink sink;
  run::StreamRows rows(sink);
  // Drop the raw samples 100..109: their HIGHRES_IMU rows must take STATUS flags.
  for (const auto& f : s.frames) {
    if (f.message_id == mav::msg::DriftlessRawSample::info.id && f.index_in_kind >= 100 && f.index_in_kind < 110) continue;
    rows.on_frame(frame_of(f.bytes));
  }
  rows.finish();
  ASSERT_EQ(sink.corrected_rows.size(), s.highres.size());
  for (std::size_t k = 0; k < s.highres.size(); ++k) {
    const std::uint16_t expected = (k >= 100 && k < 110) ? s.status[0].output_flags : s.raw[k].output_flags;
    EXPECT_EQ(sink.corrected_rows[k].flags, expected) << k;
  }
  EXPECT_EQ(rows.counts().corrected_flags_from_status, 10u);
  EXPECT_EQ(rows.counts().raw_sequence_gaps, 10u);
  EXPECT_EQ(sink.raw_rows.size(), s.raw.size() - 10);
  EXPECT_EQ(sink.bias_rows.size(), s.bias.size());
}

TEST(ToolsRunfiles, FrameBytesReproduceTheWire) {
  const SyntheticStream s = make_stream(30, 23);
  for (const auto& f : s.frames) ASSERT_EQ(run::frame_bytes(frame_of(f.bytes)), f.bytes);
}

TEST(ToolsRunfiles, TlogIsRecognisedByContent) {
  const SyntheticStream s = make_stream(5, 24);
  std::vector<std::uint8_t> tlog;
  for (const auto& f : s.frames) {
    tlog.insert(tlog.end(), 8, 0x01);
    tlog.insert(tlog.end(), f.bytes.begin(), f.bytes.end());
  }
  EXPECT_TRUE(run::looks_like_tlog(tlog));
  std::vector<std::uint8_t> raw;
  for (const auto& f : s.frames) raw.insert(raw.end(), f.bytes.begin(), f.bytes.end());
  EXPECT_FALSE(run::looks_like_tlog(raw));
}

run::RawRow good_raw_row(double t_s) {
  run::RawRow row;
  row.t_s = t_s;
  row.command_rad = {1.57, -1.57};
  row.gyro_radps = {run::Vec3{0.01, 0.02, 0.03}, run::Vec3{0.04, 0.05, 0.06}};
  row.accel_mps2 = {run::Vec3{0.1, 0.2, 9.8}, run::Vec3{0.3, 0.4, 9.7}};
  row.temp_c = {25.0, 26.0};
  return row;
}

TEST(ToolsRunfiles, ARawRowMustBeFiniteInOrderAndEachSensorWholeOrMissing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto column_of = [](const run::RawRow& row, std::optional<double> previous) -> std::string {
    const auto problem = run::check_raw_row(row, previous);
    return problem ? run::raw_columns()[problem->column] : "";
  };
  EXPECT_EQ(column_of(good_raw_row(1.0), std::nullopt), "");
  EXPECT_EQ(column_of(good_raw_row(1.005), 1.0), "");
  EXPECT_EQ(column_of(good_raw_row(1.0), 1.0), "t_s");      // repeated
  EXPECT_EQ(column_of(good_raw_row(0.9), 1.0), "t_s");      // backwards (shuffled rows)
  EXPECT_EQ(column_of(good_raw_row(1e300), 1.0), "t_s");    // a jump no run lives through
  EXPECT_EQ(column_of(good_raw_row(3000.0), 1.0), "");      // a long gap, still one run
  EXPECT_EQ(column_of(good_raw_row(inf), std::nullopt), "t_s");
  EXPECT_EQ(column_of(good_raw_row(nan), std::nullopt), "t_s");

  run::RawRow row = good_raw_row(1.0);
  row.command_rad[1] = nan;
  EXPECT_EQ(column_of(row, std::nullopt), "cmd2");
  row = good_raw_row(1.0);
  row.gyro_radps[0][1] = nan;  // one axis: not the firmware's mark for a missing sensor
  EXPECT_EQ(column_of(row, std::nullopt), "g1_y");
  row = good_raw_row(1.0);
  row.accel_mps2[1][2] = -inf;
  EXPECT_EQ(column_of(row, std::nullopt), "a2_z");
  row = good_raw_row(1.0);
  row.temp_c[1] = inf;
  EXPECT_EQ(column_of(row, std::nullopt), "temp2");
  row.temp_c[1] = nan;  // no temperature reading with this sample (imu.fifo_temperature off)
  EXPECT_EQ(column_of(row, std::nullopt), "");
  row = good_raw_row(1.0);
  row.sensor2_offset_s = -0.0025;
  EXPECT_EQ(column_of(row, std::nullopt), "");
  row.sensor2_offset_s = 2.0;  // pairs are half a period apart at most: this is damage
  EXPECT_EQ(column_of(row, std::nullopt), "sensor2_offset_s");
  row.sensor2_offset_s = nan;
  EXPECT_EQ(column_of(row, std::nullopt), "sensor2_offset_s");

  // Sensor 2 wholly missing (the unit ran on sensor 1 alone) is a good row; both missing is not.
  row = good_raw_row(1.0);
  row.gyro_radps[1] = {nan, nan, nan};
  row.accel_mps2[1] = {nan, nan, nan};
  row.temp_c[1] = nan;
  EXPECT_EQ(column_of(row, std::nullopt), "");
  row.gyro_radps[0] = {nan, nan, nan};
  row.accel_mps2[0] = {nan, nan, nan};
  row.temp_c[0] = nan;
  EXPECT_EQ(column_of(row, std::nullopt), "g1_x");
}

// raw.csv files written before sensor2_offset_s was carried end at temp2: they read as they did,
// with sensor 2 at sensor 1's instant; the other columns stay required.
TEST(ToolsRunfiles, ARawFileWithoutTheOffsetColumnReadsAsOffsetZero) {
  const std::string old_file =
      "t_s,cmd1,cmd2,g1_x,g1_y,g1_z,a1_x,a1_y,a1_z,g2_x,g2_y,g2_z,a2_x,a2_y,a2_z,temp1,temp2\n"
      "1,1.57,-1.57,0.01,0.02,0.03,0.1,0.2,9.8,0.04,0.05,0.06,0.3,0.4,9.7,25,26\n"
      "1.005,1.57,-1.57,0.01,0.02,0.03,0.1,0.2,9.8,0.04,0.05,0.06,0.3,0.4,9.7,25,26\n";
  run::RawReader reader(csv::CsvText{old_file, "old/raw.csv"});
  run::RawRow row;
  std::size_t rows = 0;
  while (reader.next(row)) {
    EXPECT_EQ(row.sensor2_offset_s, 0.0);
    EXPECT_EQ(row.accel_mps2[1][2], 9.7);
    ++rows;
  }
  EXPECT_EQ(rows, 2u);
  const std::string without_temp2 =
      "t_s,cmd1,cmd2,g1_x,g1_y,g1_z,a1_x,a1_y,a1_z,g2_x,g2_y,g2_z,a2_x,a2_y,a2_z,temp1\n"
      "1,1.57,-1.57,0.01,0.02,0.03,0.1,0.2,9.8,0.04,0.05,0.06,0.3,0.4,9.7,25\n";
  EXPECT_THROW(run::RawReader(csv::CsvText{without_temp2, "older/raw.csv"}), csv::CsvError);
}

// Found by fuzz_replay_csv: a raw.csv whose last line lost its line break (its writer was cut off)
// is read to the row before it, strict or skipping, and the torn line is said, not counted as
// skipped.
TEST(ToolsRunfiles, ARawFileCutOffInItsLastRowIsReadToTheRowBefore) {
  const fs::path dir = scratch_dir();
  {
    run::RawWriter writer(dir / "raw.csv");
    for (double t : {1.0, 1.005, 1.010}) writer.write(good_raw_row(t));
    writer.close();
  }
  std::string text = read_text(dir / "raw.csv");
  text.resize(text.size() - 20);  // into the last row
  for (const bool skip : {false, true}) {
    run::RawReader reader(csv::CsvText{text, "cut/raw.csv"}, run::ReadOptions{.skip_bad_rows = skip});
    run::RawRow row;
    std::size_t rows = 0;
    while (reader.next(row)) ++rows;
    EXPECT_EQ(rows, 2u);
    EXPECT_EQ(reader.skipped().count, 0u);
    ASSERT_TRUE(reader.skipped().torn_tail.has_value());
    EXPECT_NE(reader.skipped().torn_tail->find("cut/raw.csv: ends inside line 4"), std::string::npos)
        << *reader.skipped().torn_tail;
  }
}

TEST(ToolsRunfiles, RawReaderRefusesARowOutOfOrderOrCountsItWhenSkipping) {
  const fs::path dir = scratch_dir();
  {
    run::RawWriter writer(dir / "raw.csv");
    for (double t : {1.0, 1.005, 1e300, 1.010, 1.010, 1.015}) writer.write(good_raw_row(t));
    writer.close();
  }
  run::RawReader strict(dir / "raw.csv");
  run::RawRow row;
  ASSERT_TRUE(strict.next(row));
  ASSERT_TRUE(strict.next(row));
  try {
    strict.next(row);
    ADD_FAILURE() << "a time stamp of 1e300 was accepted";
  } catch (const csv::CsvError& e) {
    EXPECT_EQ(e.line(), 4u);
    EXPECT_NE(std::string(e.what()).find("t_s"), std::string::npos) << e.what();
  }

  run::RawReader skipping(dir / "raw.csv", run::ReadOptions{.skip_bad_rows = true});
  std::vector<double> times;
  while (skipping.next(row)) times.push_back(row.t_s);
  EXPECT_EQ(times, (std::vector<double>{1.0, 1.005, 1.010, 1.015}));
  EXPECT_EQ(skipping.skipped().count, 2u);  // the jump, and the repeated 1.010
}

}  // namespace
}  // namespace driftless::tools_test

namespace driftless::run {
namespace {

TEST(ToolsRunfilesSingleSensor, ARawSampleWithOneSensorFreshMarksTheOtherMissing) {
  mav::msg::DriftlessRawSample m;
  m.time_usec = 1'000'000;
  m.gyro1 = {0.1f, 0.2f, 0.3f};
  m.flags = static_cast<std::uint16_t>(mav::DriftlessSampleFlags::gyro1_fresh) |
            static_cast<std::uint16_t>(mav::DriftlessSampleFlags::accel1_fresh);
  const RawRow row = raw_row(m);
  EXPECT_EQ(single_sensor(row), 0);
  EXPECT_TRUE(std::isnan(row.gyro_radps[1][0]));
  EXPECT_TRUE(std::isnan(row.accel_mps2[1][2]));
  EXPECT_EQ(row.gyro_radps[0][1], static_cast<double>(0.2f));

  m.flags |= static_cast<std::uint16_t>(mav::DriftlessSampleFlags::gyro2_fresh);
  EXPECT_EQ(single_sensor(raw_row(m)), -1);
  m.flags = 0;  // a stream that does not set the bits at all: both count as present
  EXPECT_EQ(single_sensor(raw_row(m)), -1);
}

}  // namespace
}  // namespace driftless::run

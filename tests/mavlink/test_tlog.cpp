// Telemetry log writing and reading, including a log cut off by a crash.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/recording/tlog.hpp"
#include "mavlink_test_support.hpp"

namespace driftless::mav {
namespace {

struct Written {
  std::string log;
  std::vector<std::uint64_t> stamps;
  std::vector<std::vector<std::uint8_t>> frames;
};

Written write_log(std::size_t records) {
  Written w;
  std::ostringstream out(std::ios::binary);
  TlogWriter writer(out);
  Encoder encoder(1, 1);
  for (std::size_t i = 0; i < records; ++i) {
    msg::DriftlessRawSample sample = test::distinct_nonzero_message<msg::DriftlessRawSample>();
    sample.sample_seq = static_cast<std::uint32_t>(i);
    const auto frame = i % 3 == 0 ? test::encode_frame(encoder, msg::Heartbeat{}) : test::encode_frame(encoder, sample);
    const std::uint64_t stamp = 1'700'000'000'000'000ULL + 5000ULL * i;
    EXPECT_TRUE(writer.write(stamp, frame));
    w.stamps.push_back(stamp);
    w.frames.push_back(frame);
  }
  EXPECT_EQ(writer.records_written(), records);
  w.log = out.str();
  return w;
}

TEST(MavlinkTlog, TimestampIsEightBytesBigEndian) {
  std::ostringstream out(std::ios::binary);
  TlogWriter writer(out);
  const std::vector<std::uint8_t> frame{0xFD, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0x12, 0x34};
  ASSERT_TRUE(writer.write(0x0102030405060708ULL, frame));
  const std::string bytes = out.str();
  ASSERT_EQ(bytes.size(), 8 + frame.size());
  for (int i = 0; i < 8; ++i) EXPECT_EQ(static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)]), i + 1);
  EXPECT_EQ(static_cast<unsigned char>(bytes[8]), 0xFD);
}

TEST(MavlinkTlog, RoundTrip) {
  const Written w = write_log(50);
  std::istringstream in(w.log, std::ios::binary);
  TlogReader reader(in);
  TlogRecord record;
  for (std::size_t i = 0; i < w.frames.size(); ++i) {
    ASSERT_EQ(reader.next(record), TlogReader::Status::record) << reader.error();
    EXPECT_EQ(record.timestamp_us, w.stamps[i]);
    EXPECT_EQ(record.frame_bytes, w.frames[i]);
    ASSERT_TRUE(record.frame.has_value());
    if (i % 3 != 0) {
      EXPECT_EQ(decode<msg::DriftlessRawSample>(*record.frame)->sample_seq, i);
    }
  }
  EXPECT_EQ(reader.next(record), TlogReader::Status::end_of_log);
  EXPECT_EQ(reader.frame_stats().frames_ok, 50U);
  EXPECT_EQ(reader.frame_stats().sequence_gaps, 0U);
}

TEST(MavlinkTlog, TruncatedFinalFrameIsReportedWithItsOffset) {
  const Written w = write_log(10);
  const std::size_t last_record_offset = w.log.size() - 8 - w.frames.back().size();
  const std::string cut = w.log.substr(0, w.log.size() - 5);
  std::istringstream in(cut, std::ios::binary);
  TlogReader reader(in);
  TlogRecord record;
  for (int i = 0; i < 9; ++i) ASSERT_EQ(reader.next(record), TlogReader::Status::record);
  EXPECT_EQ(reader.next(record), TlogReader::Status::truncated_record);
  EXPECT_NE(reader.error().find("truncated"), std::string::npos);
  // Where the complete records end, as for a torn timestamp (a cut after the timestamp named the
  // file's end instead, and ToolsPowerCut failed when a kill landed there).
  EXPECT_NE(reader.error().find("truncated at byte " + std::to_string(last_record_offset) + ":"), std::string::npos)
      << reader.error();
  EXPECT_NE(reader.error().find(std::to_string(w.frames.back().size() - 5) + " of " +
                                std::to_string(w.frames.back().size())),
            std::string::npos)
      << reader.error();
  EXPECT_EQ(reader.next(record), TlogReader::Status::truncated_record);  // stays put
}

// A three-record log cut `into_last` bytes into its last record: what the reader says of it, and
// where the complete records end.
struct CutLog {
  std::string error;
  std::size_t complete_end = 0;
};
CutLog read_cut_into_last_record(std::size_t into_last) {
  const Written w = write_log(3);
  CutLog out;
  out.complete_end = w.log.size() - 8 - w.frames.back().size();
  std::istringstream in(w.log.substr(0, out.complete_end + into_last), std::ios::binary);
  TlogReader reader(in);
  TlogRecord record;
  EXPECT_EQ(reader.next(record), TlogReader::Status::record);
  EXPECT_EQ(reader.next(record), TlogReader::Status::record);
  EXPECT_EQ(reader.next(record), TlogReader::Status::truncated_record);
  out.error = reader.error();
  return out;
}

TEST(MavlinkTlog, TruncatedTimestampIsReported) {
  const CutLog cut = read_cut_into_last_record(5);
  EXPECT_NE(cut.error.find("5 of 8 timestamp bytes"), std::string::npos) << cut.error;
  EXPECT_NE(cut.error.find("truncated at byte " + std::to_string(cut.complete_end) + ":"), std::string::npos) << cut.error;
}

// Cut just after a whole timestamp, as a kill can land between the two writes of a record.
TEST(MavlinkTlog, ACutAfterTheTimestampNamesWhereTheCompleteRecordsEnd) {
  const CutLog cut = read_cut_into_last_record(8);
  EXPECT_NE(cut.error.find("truncated at byte " + std::to_string(cut.complete_end) + ":"), std::string::npos) << cut.error;
  EXPECT_NE(cut.error.find("0 of 10 frame header bytes"), std::string::npos) << cut.error;
}

std::size_t record_offset(const Written& w, std::size_t index) {
  std::size_t offset = 0;
  for (std::size_t i = 0; i < index; ++i) offset += tlog_timestamp_length + w.frames[i].size();
  return offset;
}

// Reads every record; the stamps of the records read, in order.
std::vector<std::uint64_t> read_stamps(TlogReader& reader, TlogReader::Status& final_status) {
  std::vector<std::uint64_t> stamps;
  TlogRecord record;
  while ((final_status = reader.next(record)) == TlogReader::Status::record) {
    EXPECT_TRUE(record.frame.has_value()) << "record at byte " << record.file_offset;
    stamps.push_back(record.timestamp_us);
  }
  return stamps;
}

TEST(MavlinkTlog, RecordWithoutAStartByteIsSkippedAndTheNextKeepsItsStamp) {
  const Written w = write_log(2);
  std::string log = w.log;
  log[8] = 0x00;  // the first frame's start byte
  std::istringstream in(log, std::ios::binary);
  TlogReader reader(in);
  TlogReader::Status status{};
  EXPECT_EQ(read_stamps(reader, status), std::vector<std::uint64_t>{w.stamps[1]});
  EXPECT_EQ(status, TlogReader::Status::end_of_log) << reader.error();
  EXPECT_EQ(reader.damaged_records(), 1U);
  EXPECT_EQ(reader.bytes_skipped(), record_offset(w, 1));
  EXPECT_EQ(reader.first_damage_offset(), 0U);
}

// A damaged length byte puts the record's end in the wrong place; before the fix, every record
// after it lost its stamp.
TEST(MavlinkTlog, DamagedLengthSkipsTheRecordAndLaterRecordsKeepTheirStamps) {
  const Written w = write_log(12);
  std::string log = w.log;
  const std::size_t damaged = 4;
  log[record_offset(w, damaged) + 8 + 1] = static_cast<char>(log[record_offset(w, damaged) + 8 + 1] + 40);
  std::istringstream in(log, std::ios::binary);
  TlogReader reader(in);
  TlogReader::Status status{};
  std::vector<std::uint64_t> expected = w.stamps;
  expected.erase(expected.begin() + damaged);
  EXPECT_EQ(read_stamps(reader, status), expected);
  EXPECT_EQ(status, TlogReader::Status::end_of_log) << reader.error();
  EXPECT_EQ(reader.damaged_records(), 1U);
  EXPECT_EQ(reader.bytes_skipped(), tlog_timestamp_length + w.frames[damaged].size());
  EXPECT_EQ(reader.first_damage_offset(), record_offset(w, damaged));
  EXPECT_EQ(reader.frame_stats().crc_errors, 0U);  // the skipped bytes are not frames that arrived
}

TEST(MavlinkTlog, DamageWithNoIntactRecordAfterItIsABadRecord) {
  const Written w = write_log(3);
  std::string log = w.log;
  log[record_offset(w, 2) + 8] = 0x00;
  std::istringstream in(log, std::ios::binary);
  TlogReader reader(in);
  TlogReader::Status status{};
  EXPECT_EQ(read_stamps(reader, status).size(), 2U);
  EXPECT_EQ(status, TlogReader::Status::bad_record);
  EXPECT_NE(reader.error().find("byte " + std::to_string(record_offset(w, 2))), std::string::npos) << reader.error();
}

// Found by fuzz_tlog_reader: a record whose own frame failed its CRC came back with a frame the
// parser found inside it.
TEST(MavlinkTlog, FrameInsideADamagedFrameIsNotTheRecordsFrame) {
  Written w = write_log(3);  // heartbeat, raw sample, raw sample
  std::string log = w.log;
  Encoder other(9, 9);
  const auto inner = test::encode_frame(other, msg::Heartbeat{});
  const std::size_t payload_at = record_offset(w, 1) + tlog_timestamp_length + header_length_v2;
  std::copy(inner.begin(), inner.end(), log.begin() + static_cast<std::ptrdiff_t>(payload_at + 4));
  std::istringstream in(log, std::ios::binary);
  TlogReader reader(in);
  TlogRecord record;
  ASSERT_EQ(reader.next(record), TlogReader::Status::record);
  ASSERT_EQ(reader.next(record), TlogReader::Status::record);
  EXPECT_EQ(record.timestamp_us, w.stamps[1]);
  EXPECT_FALSE(record.frame.has_value());
  ASSERT_EQ(reader.next(record), TlogReader::Status::record);
  EXPECT_TRUE(record.frame.has_value());
  EXPECT_EQ(reader.damaged_records(), 0U);
}

TEST(MavlinkTlog, CorruptFrameIsARecordWithoutADecodedFrame) {
  std::string log = write_log(2).log;
  log[8 + 12] = static_cast<char>(log[8 + 12] ^ 0x10);  // payload byte of the first frame
  std::istringstream in(log, std::ios::binary);
  TlogReader reader(in);
  TlogRecord record;
  ASSERT_EQ(reader.next(record), TlogReader::Status::record);
  EXPECT_FALSE(record.frame.has_value());
  EXPECT_EQ(reader.frame_stats().crc_errors, 1U);
  ASSERT_EQ(reader.next(record), TlogReader::Status::record);
  EXPECT_TRUE(record.frame.has_value());
}

}  // namespace
}  // namespace driftless::mav

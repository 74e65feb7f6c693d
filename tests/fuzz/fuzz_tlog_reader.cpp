// The tlog reader on arbitrary bytes. Checked: records come in file order without overlapping, each
// is the bytes of the file at its offset (stamp big-endian, frame as written), skipped and read
// bytes never exceed the file, a decoded frame's CRC verifies over its record's bytes, and the
// reader ends (end_of_log, truncated_record or bad_record) and then stays there.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>

#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/recording/tlog.hpp"
#include "fuzz_check.hpp"

namespace {

using namespace driftless::mav;

bool crc_verifies(std::span<const std::uint8_t> frame, const MessageInfo& info) {
  if (frame.size() < header_length_v2 + checksum_length) return false;
  const std::size_t crc_offset = header_length_v2 + frame[1];
  if (frame.size() < crc_offset + checksum_length) return false;
  Crc16Mcrf4xx crc;
  crc.add(frame.subspan(1, crc_offset - 1));
  crc.add(info.crc_extra);
  return crc.value() == static_cast<std::uint16_t>(frame[crc_offset] | (frame[crc_offset + 1] << 8));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::istringstream in(bytes, std::ios::binary);
  TlogReader reader(in);
  TlogRecord record;
  TlogReader::Status status{};
  std::uint64_t next_free = 0;  // first byte after the last record
  std::uint64_t record_bytes = 0;
  std::size_t records = 0;
  while ((status = reader.next(record)) == TlogReader::Status::record) {
    ++records;
    FUZZ_CHECK(records <= size / (tlog_timestamp_length + 1), "no more records than the file can hold");
    FUZZ_CHECK(record.file_offset >= next_free, "records in file order, not overlapping");
    const std::uint64_t end = record.file_offset + tlog_timestamp_length + record.frame_bytes.size();
    FUZZ_CHECK(end <= size, "a record lies inside the file");
    std::uint64_t stamp = 0;
    for (std::size_t i = 0; i < tlog_timestamp_length; ++i) stamp = (stamp << 8) | data[record.file_offset + i];
    FUZZ_CHECK(stamp == record.timestamp_us, "the stamp is the record's first 8 bytes, big-endian");
    FUZZ_CHECK(std::equal(record.frame_bytes.begin(), record.frame_bytes.end(),
                          data + record.file_offset + tlog_timestamp_length),
               "the frame bytes are the file's bytes after the stamp");
    FUZZ_CHECK(!record.frame_bytes.empty() && (record.frame_bytes[0] == magic_v2 || record.frame_bytes[0] == magic_v1),
               "a record's frame starts with a start byte");
    if (record.frame) {
      const MessageInfo* info = find_message(dialect_messages, record.frame->message_id);
      FUZZ_CHECK(info != nullptr, "a decoded frame is of the dialect");
      FUZZ_CHECK(crc_verifies(record.frame_bytes, *info), "a decoded frame's CRC verifies over its record");
      FUZZ_CHECK(record.frame->payload_length == record.frame_bytes[1], "the decoded length is the record's");
    }
    record_bytes += end - record.file_offset;
    next_free = end;
  }
  FUZZ_CHECK(status == TlogReader::Status::end_of_log || status == TlogReader::Status::truncated_record ||
                 status == TlogReader::Status::bad_record,
             "the reader ends with a terminal status");
  FUZZ_CHECK(reader.next(record) == status, "and stays there");
  FUZZ_CHECK(record_bytes + reader.bytes_skipped() <= size, "read and skipped bytes are within the file");
  FUZZ_CHECK((reader.damaged_records() == 0) == !reader.first_damage_offset().has_value(),
             "damage is counted exactly when it is located");
  if (status != TlogReader::Status::end_of_log) FUZZ_CHECK(!reader.error().empty(), "a bad end says why");
  return 0;
}

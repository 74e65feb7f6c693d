#pragma once
// Telemetry logs (.tlog) as QGroundControl and MAVProxy write them: each record is an 8-byte
// big-endian timestamp in microseconds (Unix epoch) followed by one complete MAVLink frame.
// Laptop-side: uses iostreams and the heap.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/message_info.hpp"
#include "driftless/mavlink/parser.hpp"

namespace driftless::mav {

inline constexpr std::size_t tlog_timestamp_length = 8;

class TlogWriter {
 public:
  explicit TlogWriter(std::ostream& out) : out_(out) {}
  // Returns false if the stream failed.
  bool write(std::uint64_t timestamp_us, std::span<const std::uint8_t> frame_bytes);
  [[nodiscard]] std::uint64_t records_written() const { return records_; }

 private:
  std::ostream& out_;
  std::uint64_t records_ = 0;
};

struct TlogRecord {
  std::uint64_t timestamp_us = 0;
  std::uint64_t file_offset = 0;        // of the timestamp (64-bit: a 32-bit size_t wraps at 4 GiB)
  std::vector<std::uint8_t> frame_bytes;
  std::optional<Frame> frame;           // set when the frame is a valid MAVLink 2 frame we know
};

class TlogReader {
 public:
  enum class Status : std::uint8_t {
    record,            // a complete record was read
    end_of_log,        // clean end: the last record was complete
    truncated_record,  // the log ends inside a record (e.g. the writer was killed); see error()
    bad_record,        // bytes after a timestamp are not a MAVLink frame start; see error()
  };

  explicit TlogReader(std::istream& in, std::span<const MessageInfo> messages = dialect_messages)
      : in_(in), parser_(messages) {}

  // Reads the next record. After truncated_record or bad_record the reader stays at that status.
  Status next(TlogRecord& record);

  // Human-readable reason for truncated_record or bad_record, naming the byte offset.
  [[nodiscard]] const std::string& error() const { return error_; }
  // Parser counters over all frames read (CRC errors, unknown ids, sequence gaps, ...).
  [[nodiscard]] const ParserStats& frame_stats() const { return parser_.stats(); }

 private:
  Status fail(Status status, std::string message);
  std::size_t read_up_to(std::uint8_t* dest, std::size_t count);

  std::istream& in_;
  Parser parser_;
  std::uint64_t offset_ = 0;
  std::optional<Status> terminal_;
  std::string error_;
};

}  // namespace driftless::mav

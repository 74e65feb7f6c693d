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
    bad_record,        // damaged bytes and no intact record after them up to the end; see error()
  };

  explicit TlogReader(std::istream& in, std::span<const MessageInfo> messages = dialect_messages)
      : in_(in), messages_(messages), parser_(messages) {}

  // Reads the next record. A damaged stretch (a record whose frame fails its CRC and is not
  // followed by a record boundary, bytes where a frame start should be) is skipped up to the next
  // intact record, which keeps its own timestamp; damaged_records() counts the stretches. After
  // truncated_record or bad_record the reader stays at that status.
  Status next(TlogRecord& record);

  // Signed frames are verified with this key (parser.hpp).
  void set_signing_key(const SigningKey& key) { parser_.set_signing_key(key); }

  // Human-readable reason for truncated_record or bad_record, naming the byte offset.
  [[nodiscard]] const std::string& error() const { return error_; }
  // Parser counters over all frames read (CRC errors, unknown ids, sequence gaps, ...).
  [[nodiscard]] const ParserStats& frame_stats() const { return parser_.stats(); }
  [[nodiscard]] std::uint64_t damaged_records() const { return damaged_records_; }
  [[nodiscard]] std::uint64_t bytes_skipped() const { return bytes_skipped_; }
  [[nodiscard]] std::optional<std::uint64_t> first_damage_offset() const { return first_damage_offset_; }

 private:
  enum class Shape : std::uint8_t { cut_off, no_frame_start, complete };
  // The bytes from `at` (relative to the read position) seen as a record.
  struct Candidate {
    Shape shape = Shape::cut_off;  // cut_off: the log ends before the record does
    std::size_t length = 0;        // stamp + frame, when complete
    bool verified = false;         // a frame of the dialect whose CRC checks out
  };
  Status fail(Status status, std::string message);
  // Makes up to `count` bytes from the read position available; returns how many there are.
  std::size_t available(std::size_t count);
  void skip(std::size_t count);
  Candidate candidate_at(std::size_t at);
  bool record_boundary_at(std::size_t at);
  std::string cut_off_message(std::uint64_t record_offset);

  std::istream& in_;
  std::span<const MessageInfo> messages_;
  Parser parser_;
  std::vector<std::uint8_t> window_;  // bytes read from the file and not yet consumed, from start_
  std::size_t start_ = 0;
  std::uint64_t offset_ = 0;          // file offset of window_[start_]
  std::optional<Status> terminal_;
  std::string error_;
  std::uint64_t damaged_records_ = 0;
  std::uint64_t bytes_skipped_ = 0;
  std::optional<std::uint64_t> first_damage_offset_;
};

}  // namespace driftless::mav

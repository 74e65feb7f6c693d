#include "driftless/recording/tlog.hpp"

#include <array>
#include <istream>
#include <ostream>

#include "driftless/mavlink/crc.hpp"

namespace driftless::mav {

bool TlogWriter::write(std::uint64_t timestamp_us, std::span<const std::uint8_t> frame_bytes) {
  std::array<char, tlog_timestamp_length> stamp{};
  for (std::size_t i = 0; i < stamp.size(); ++i) {
    stamp[i] = static_cast<char>((timestamp_us >> (8 * (stamp.size() - 1 - i))) & 0xFF);
  }
  out_.write(stamp.data(), static_cast<std::streamsize>(stamp.size()));
  out_.write(reinterpret_cast<const char*>(frame_bytes.data()), static_cast<std::streamsize>(frame_bytes.size()));
  if (!out_) return false;
  ++records_;
  return true;
}

namespace {

constexpr std::size_t kReadChunk = 64 * 1024;
// How far a search for the next intact record looks before it lets go of what it passed.
constexpr std::size_t kSearchWindow = 64 * 1024;

}  // namespace

std::size_t TlogReader::available(std::size_t count) {
  while (window_.size() - start_ < count && in_) {
    if (start_ > 0) {
      window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(start_));
      start_ = 0;
    }
    const std::size_t held = window_.size();
    window_.resize(held + kReadChunk);
    in_.read(reinterpret_cast<char*>(window_.data() + held), static_cast<std::streamsize>(kReadChunk));
    window_.resize(held + static_cast<std::size_t>(in_.gcount()));
  }
  return std::min(count, window_.size() - start_);
}

void TlogReader::skip(std::size_t count) {
  start_ += count;
  offset_ += count;
}

TlogReader::Candidate TlogReader::candidate_at(std::size_t at) {
  Candidate c;
  const std::size_t frame_at = at + tlog_timestamp_length;
  if (available(frame_at + 1) < frame_at + 1) return c;
  const std::uint8_t start_byte = window_[start_ + frame_at];
  if (start_byte != magic_v2 && start_byte != magic_v1) {
    c.shape = Shape::no_frame_start;
    return c;
  }
  const bool v2 = start_byte == magic_v2;
  const std::size_t header_length = v2 ? header_length_v2 : header_length_v1;
  if (available(frame_at + header_length) < frame_at + header_length) return c;
  const std::uint8_t* header = window_.data() + start_ + frame_at;
  const bool is_signed = v2 && (header[2] & incompat_flag_signed) != 0;
  const std::size_t frame_length = header_length + header[1] + checksum_length + (is_signed ? signature_length : 0);
  if (available(frame_at + frame_length) < frame_at + frame_length) return c;
  header = window_.data() + start_ + frame_at;  // available() may have moved the window
  c.shape = Shape::complete;
  c.length = tlog_timestamp_length + frame_length;
  if (v2 && header[1] > 0) {
    const auto* info = find_message(messages_, static_cast<std::uint32_t>(header[7] | (header[8] << 8) | (header[9] << 16)));
    if (info != nullptr && header[1] <= info->max_payload_length) {
      const std::size_t crc_offset = header_length + header[1];
      const std::uint8_t* frame = header;
      Crc16Mcrf4xx crc;
      crc.add(std::span<const std::uint8_t>(frame + 1, crc_offset - 1));
      crc.add(info->crc_extra);
      c.verified = crc.value() == static_cast<std::uint16_t>(frame[crc_offset] | (frame[crc_offset + 1] << 8));
    }
  }
  return c;
}

bool TlogReader::record_boundary_at(std::size_t at) {
  const std::size_t frame_at = at + tlog_timestamp_length;
  if (available(frame_at + 1) < frame_at + 1) return true;  // the log ends there (perhaps inside a record)
  const std::uint8_t start_byte = window_[start_ + frame_at];
  return start_byte == magic_v2 || start_byte == magic_v1;
}

std::string TlogReader::cut_off_message(std::uint64_t record_offset) {
  const std::size_t held = available(kSearchWindow);
  const std::size_t stamp = tlog_timestamp_length;
  if (held < stamp) {
    return "tlog truncated at byte " + std::to_string(record_offset) + ": final record has only " +
           std::to_string(held) + " of 8 timestamp bytes";
  }
  const std::uint8_t* frame = window_.data() + start_ + stamp;
  const std::size_t frame_bytes = held - stamp;
  const std::size_t header_length = frame_bytes > 0 && frame[0] == magic_v1 ? header_length_v1 : header_length_v2;
  // The byte named is always where the complete records end, whatever part of the torn one is there.
  const std::string where = "tlog truncated at byte " + std::to_string(record_offset) + ": final record (" +
                            std::to_string(held) + " bytes, to the end of the file) has ";
  if (frame_bytes < header_length) {
    return where + std::to_string(frame_bytes) + " of " + std::to_string(header_length) + " frame header bytes";
  }
  const bool is_signed = header_length == header_length_v2 && (frame[2] & incompat_flag_signed) != 0;
  const std::size_t total = header_length + frame[1] + checksum_length + (is_signed ? signature_length : 0);
  return where + std::to_string(frame_bytes) + " of " + std::to_string(total) + " frame bytes";
}

TlogReader::Status TlogReader::fail(Status status, std::string message) {
  terminal_ = status;
  error_ = std::move(message);
  return status;
}

TlogReader::Status TlogReader::next(TlogRecord& record) {
  if (terminal_) return *terminal_;
  record = TlogRecord{};
  const std::uint64_t record_offset = offset_;
  if (available(1) == 0) {
    terminal_ = Status::end_of_log;
    return Status::end_of_log;
  }

  Candidate here = candidate_at(0);
  // A frame that fails its CRC is still a record when the next record starts where its length
  // says (a damaged payload byte, a message of another dialect); otherwise its length is not to
  // be trusted either, and the records after it are found by searching.
  if (!(here.shape == Shape::complete && (here.verified || record_boundary_at(here.length)))) {
    const bool cut_off = here.shape == Shape::cut_off;
    const std::string reason =
        cut_off ? cut_off_message(record_offset)
                : "tlog record at byte " + std::to_string(record_offset) +
                      (here.shape == Shape::no_frame_start
                           ? ": expected a MAVLink start byte (0xFD or 0xFE) after the timestamp"
                           : ": its frame fails its CRC and no record starts where its length ends");
    std::size_t at = 1;
    while (true) {
      if (available(at + tlog_timestamp_length + 1) < at + tlog_timestamp_length + 1) {
        return fail(cut_off ? Status::truncated_record : Status::bad_record,
                    cut_off ? reason : reason + "; no intact record follows");
      }
      if (window_[start_ + at + tlog_timestamp_length] == magic_v2) {
        const Candidate there = candidate_at(at);
        if (there.verified && record_boundary_at(at + there.length)) break;
      }
      if (++at == kSearchWindow) {  // let go of what was searched, so memory stays bounded
        skip(at);
        bytes_skipped_ += at;
        at = 0;
      }
    }
    skip(at);
    bytes_skipped_ += at;
    ++damaged_records_;
    if (!first_damage_offset_) first_damage_offset_ = record_offset;
    here = candidate_at(0);
  }

  record.file_offset = offset_;
  const std::uint8_t* bytes = window_.data() + start_;
  for (std::size_t i = 0; i < tlog_timestamp_length; ++i) record.timestamp_us = (record.timestamp_us << 8) | bytes[i];
  record.frame_bytes.assign(bytes + tlog_timestamp_length, bytes + here.length);
  skip(here.length);
  // The record's frame is the one at its start; the parser may also find frames inside a frame
  // that failed its CRC (or inside a signature), which are no part of this record.
  const bool keep_frame = here.verified;
  // Only a frame that is the whole record (with a key, a record whose signature failed is searched
  // again, and a frame inside its payload is not the record's).
  const auto take_first = [&record, keep_frame](const Frame& frame) {
    if (keep_frame && !record.frame && frame_length_v2(frame.payload_length, frame.is_signed()) == record.frame_bytes.size())
      record.frame = frame;
  };
  parser_.feed(record.frame_bytes, take_first);
  parser_.finish(take_first);
  return Status::record;
}

}  // namespace driftless::mav

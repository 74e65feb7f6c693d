#include "driftless/recording/tlog.hpp"

#include <array>
#include <istream>
#include <ostream>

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

std::size_t TlogReader::read_up_to(std::uint8_t* dest, std::size_t count) {
  in_.read(reinterpret_cast<char*>(dest), static_cast<std::streamsize>(count));
  const auto got = static_cast<std::size_t>(in_.gcount());
  offset_ += got;
  return got;
}

TlogReader::Status TlogReader::fail(Status status, std::string message) {
  terminal_ = status;
  error_ = std::move(message);
  return status;
}

TlogReader::Status TlogReader::next(TlogRecord& record) {
  if (terminal_) return *terminal_;
  record = TlogRecord{};
  record.file_offset = offset_;

  std::array<std::uint8_t, tlog_timestamp_length> stamp{};
  const std::size_t stamp_bytes = read_up_to(stamp.data(), stamp.size());
  if (stamp_bytes == 0) {
    terminal_ = Status::end_of_log;
    return Status::end_of_log;
  }
  if (stamp_bytes < stamp.size()) {
    return fail(Status::truncated_record, "tlog truncated at byte " + std::to_string(record.file_offset) +
                                              ": final record has only " + std::to_string(stamp_bytes) +
                                              " of 8 timestamp bytes");
  }
  for (const std::uint8_t b : stamp) record.timestamp_us = (record.timestamp_us << 8) | b;

  // Read the frame header far enough to know the frame length.
  std::array<std::uint8_t, header_length_v2> header{};
  std::size_t have = read_up_to(header.data(), 1);
  const bool v2 = have == 1 && header[0] == magic_v2;
  const bool v1 = have == 1 && header[0] == magic_v1;
  if (have == 1 && !v1 && !v2) {
    return fail(Status::bad_record, "tlog record at byte " + std::to_string(record.file_offset) +
                                        ": expected a MAVLink start byte (0xFD or 0xFE) after the timestamp");
  }
  const std::size_t header_length = v1 ? header_length_v1 : header_length_v2;
  if (have == 1) have += read_up_to(header.data() + 1, header_length - 1);
  if (have < header_length) {
    return fail(Status::truncated_record, "tlog truncated at byte " + std::to_string(offset_) +
                                              ": final record (starting at byte " +
                                              std::to_string(record.file_offset) + ") has " + std::to_string(have) +
                                              " of " + std::to_string(header_length) + " frame header bytes");
  }
  const bool is_signed = v2 && (header[2] & incompat_flag_signed) != 0;
  const std::size_t total = header_length + header[1] + checksum_length + (is_signed ? signature_length : 0);
  record.frame_bytes.assign(header.begin(), header.begin() + static_cast<std::ptrdiff_t>(header_length));
  record.frame_bytes.resize(total);
  const std::size_t body = read_up_to(record.frame_bytes.data() + header_length, total - header_length);
  if (body < total - header_length) {
    return fail(Status::truncated_record, "tlog truncated at byte " + std::to_string(offset_) +
                                              ": final record (starting at byte " +
                                              std::to_string(record.file_offset) + ") has " +
                                              std::to_string(header_length + body) + " of " + std::to_string(total) +
                                              " frame bytes");
  }
  parser_.feed(record.frame_bytes, [&record](const Frame& frame) { record.frame = frame; });
  parser_.finish([&record](const Frame& frame) { record.frame = frame; });
  return Status::record;
}

}  // namespace driftless::mav

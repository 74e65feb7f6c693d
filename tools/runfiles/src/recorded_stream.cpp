#include "driftless/runfiles/recorded_stream.hpp"

#include <array>
#include <fstream>
#include <stdexcept>

#include "driftless/mavlink/crc.hpp"
#include "driftless/mavlink/message_info.hpp"
#include "driftless/recording/tlog.hpp"

namespace driftless::run {
namespace {

constexpr std::size_t kSniffBytes = 2 * (mav::tlog_timestamp_length + mav::max_frame_length_v2);

// Length of the frame starting at `at` judged from its header, or 0 if no frame starts there.
std::size_t frame_length_at(std::span<const std::uint8_t> bytes, std::size_t at) {
  if (at + 3 > bytes.size()) return 0;
  if (bytes[at] == mav::magic_v2) {
    const bool is_signed = (bytes[at + 2] & mav::incompat_flag_signed) != 0;
    return mav::frame_length_v2(bytes[at + 1], is_signed);
  }
  if (bytes[at] == mav::magic_v1) return mav::header_length_v1 + bytes[at + 1] + mav::checksum_length;
  return 0;
}

std::vector<std::uint8_t> read_head(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
  std::vector<std::uint8_t> head(kSniffBytes);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

mav::ParserStats read_raw_bytes(std::istream& in, const FrameCallback& on_frame,
                                const std::optional<mav::SigningKey>& signing_key) {
  mav::Parser parser;
  if (signing_key) parser.set_signing_key(*signing_key);
  std::array<char, 8192> chunk{};
  const auto deliver = [&on_frame](const mav::Frame& f) { on_frame(f, 0); };
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    parser.feed(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(chunk.data()), got), deliver);
  }
  parser.finish(deliver);
  return parser.stats();
}

}  // namespace

bool looks_like_tlog(std::span<const std::uint8_t> head) {
  constexpr std::size_t stamp = mav::tlog_timestamp_length;
  const std::size_t first = frame_length_at(head, stamp);
  if (first == 0) return false;
  const std::size_t next_record = stamp + first;
  if (next_record >= head.size()) return next_record == head.size();  // a one-record log
  return frame_length_at(head, next_record + stamp) != 0;
}

RecordingFormat detect_recording_format(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> head = read_head(path);
  if (path.extension() == ".tlog") return RecordingFormat::tlog;
  return looks_like_tlog(head) ? RecordingFormat::tlog : RecordingFormat::raw_bytes;
}

void accumulate(mav::ParserStats& total, const mav::ParserStats& more) {
  total.frames_ok += more.frames_ok;
  total.crc_errors += more.crc_errors;
  total.length_errors += more.length_errors;
  total.incompatible_frames += more.incompatible_frames;
  total.unknown_messages += more.unknown_messages;
  total.v1_frames += more.v1_frames;
  total.signed_frames += more.signed_frames;
  total.signature_errors += more.signature_errors;
  total.bytes_dropped += more.bytes_dropped;
  total.sequence_gaps += more.sequence_gaps;
  total.untracked_source_frames += more.untracked_source_frames;
  if (more.unknown_messages > 0) {
    total.last_unknown_message_id = more.last_unknown_message_id;
    total.last_unknown_system_id = more.last_unknown_system_id;
    total.last_unknown_component_id = more.last_unknown_component_id;
  }
}

RecordingRead read_recording(const std::filesystem::path& path, const FrameCallback& on_frame,
                             const std::optional<mav::SigningKey>& signing_key) {
  RecordingRead result;
  result.format = detect_recording_format(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
  if (result.format == RecordingFormat::raw_bytes) {
    result.stats = read_raw_bytes(in, on_frame, signing_key);
    if (in.bad()) throw std::runtime_error(path.string() + ": read error");
    return result;
  }

  mav::TlogReader reader(in);
  if (signing_key) reader.set_signing_key(*signing_key);
  mav::TlogRecord record;
  std::uint64_t resume_offset = 0;  // just after the last record whose frame was intact
  mav::TlogReader::Status status{};
  while ((status = reader.next(record)) == mav::TlogReader::Status::record) {
    ++result.records;
    if (!record.frame) continue;
    on_frame(*record.frame, record.timestamp_us);
    resume_offset = record.file_offset + mav::tlog_timestamp_length + record.frame_bytes.size();
  }
  result.stats = reader.frame_stats();
  if (reader.damaged_records() > 0) {
    result.warnings.push_back(path.string() + ": " + std::to_string(reader.damaged_records()) +
                              " damaged record(s) skipped (" + std::to_string(reader.bytes_skipped()) +
                              " bytes, the first at byte " + std::to_string(reader.first_damage_offset().value_or(0)) +
                              "); the records after them kept their timestamps");
  }
  if (status == mav::TlogReader::Status::truncated_record) {
    result.warnings.push_back(path.string() + ": " + reader.error() + " (every complete record before it was read)");
  } else if (status == mav::TlogReader::Status::bad_record) {
    result.warnings.push_back(path.string() + ": " + reader.error() + "; from byte " + std::to_string(resume_offset) +
                              " on the file was searched as a raw byte stream (timestamps lost)");
    std::ifstream rest(path, std::ios::binary);
    rest.seekg(static_cast<std::streamoff>(resume_offset));
    accumulate(result.stats, read_raw_bytes(rest, on_frame, signing_key));
  }
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  return result;
}

std::vector<std::uint8_t> frame_bytes(const mav::Frame& frame) {
  const bool keep_signature = frame.signature_verified;
  std::vector<std::uint8_t> out(mav::frame_length_v2(frame.payload_length, keep_signature));
  out[0] = mav::magic_v2;
  out[1] = frame.payload_length;
  out[2] = keep_signature ? frame.incompat_flags
                          : static_cast<std::uint8_t>(frame.incompat_flags & ~mav::incompat_flag_signed);
  out[3] = frame.compat_flags;
  out[4] = frame.sequence;
  out[5] = frame.system_id;
  out[6] = frame.component_id;
  out[7] = static_cast<std::uint8_t>(frame.message_id & 0xFF);
  out[8] = static_cast<std::uint8_t>((frame.message_id >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((frame.message_id >> 16) & 0xFF);
  std::copy_n(frame.payload.begin(), frame.payload_length, out.begin() + mav::header_length_v2);
  mav::Crc16Mcrf4xx crc;
  crc.add(std::span<const std::uint8_t>(out).subspan(1, mav::header_length_v2 - 1 + frame.payload_length));
  const mav::MessageInfo* info = mav::find_message(mav::dialect_messages, frame.message_id);
  crc.add(info != nullptr ? info->crc_extra : std::uint8_t{0});
  out[mav::header_length_v2 + frame.payload_length] = static_cast<std::uint8_t>(crc.value() & 0xFF);
  out[mav::header_length_v2 + frame.payload_length + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
  if (keep_signature) {
    const std::size_t checked = mav::header_length_v2 + frame.payload_length + mav::checksum_length;
    mav::write_trailer({frame.signing_link_id, frame.signing_timestamp, frame.signature},
                       std::span<std::uint8_t>(out).subspan(checked).first<mav::signature_length>());
  }
  return out;
}

}  // namespace driftless::run

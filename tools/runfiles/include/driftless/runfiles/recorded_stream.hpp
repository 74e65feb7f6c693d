#pragma once
// Reading a recorded MAVLink stream from a file: a .tlog (8-byte timestamp + frame per record) or
// a raw byte capture (what `cat /dev/ttyUSB0 > capture.bin` gives). A damaged record in a tlog is
// skipped and counted, and the records after it keep their timestamps; only when no intact record
// follows the damage is the rest searched as a raw byte stream (timestamps lost), so every intact
// frame after it is still delivered.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/mavlink/signing.hpp"

namespace driftless::run {

enum class RecordingFormat { tlog, raw_bytes };

// .tlog by extension; otherwise by content (a plausible first record: a MAVLink frame right after
// 8 timestamp bytes, and the next record, if any, shaped the same way).
[[nodiscard]] RecordingFormat detect_recording_format(const std::filesystem::path& path);
// True when the file starts like a tlog (the content test above).
[[nodiscard]] bool looks_like_tlog(std::span<const std::uint8_t> head);

struct RecordingRead {
  RecordingFormat format = RecordingFormat::raw_bytes;
  mav::ParserStats stats;    // over the whole file, including any raw-byte fallback
  std::uint64_t records = 0;  // tlog records read (tlog only)
  std::vector<std::string> warnings;  // truncation or damage, naming the byte offset
};

// timestamp_us: the tlog record's stamp; 0 for raw byte captures.
using FrameCallback = std::function<void(const mav::Frame& frame, std::uint64_t timestamp_us)>;

// Throws std::runtime_error naming the file when it cannot be opened or read. With a signing key,
// signed frames are delivered only when their signature matches (the rest count as
// signature_errors); judging unsigned ones and replays is the caller's (mav::judge_signature).
RecordingRead read_recording(const std::filesystem::path& path, const FrameCallback& on_frame,
                             const std::optional<mav::SigningKey>& signing_key = std::nullopt);

// The wire bytes of a delivered frame (MAVLink 2, payload as received), for a tlog: signed as
// received when its signature was verified, otherwise unsigned.
[[nodiscard]] std::vector<std::uint8_t> frame_bytes(const mav::Frame& frame);

// Adds the counters of `more` to `total` (the last-unknown fields take `more`'s when it has any).
void accumulate(mav::ParserStats& total, const mav::ParserStats& more);

}  // namespace driftless::run

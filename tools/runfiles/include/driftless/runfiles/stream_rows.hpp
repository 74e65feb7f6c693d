#pragma once
// Turns the unit's decoded MAVLink frames into run-file rows, as driftless-recv writes them.
//
// corrected.csv rows come from HIGHRES_IMU; their flags are the output_flags of the
// DRIFTLESS_RAW_SAMPLE with the same time_usec (the unit sends it right after the HIGHRES_IMU of
// the same sample). A HIGHRES_IMU whose raw sample never arrives (lost frame, raw stream
// decimated) takes the latest DRIFTLESS_STATUS.output_flags instead, and is counted.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/status_text.hpp"
#include "driftless/recording/run_rows.hpp"

namespace driftless::run {

class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void corrected(const CorrectedRow& row) = 0;
  virtual void bias(const BiasRow& row) = 0;
  virtual void raw(const RawRow& row) = 0;
  // Each DRIFTLESS_STATUS; a sink that keeps none ignores it.
  virtual void status(const StatusRow& /*row*/) {}
  // Each text the unit sent (STATUSTEXT, its chunks put together), every time it came.
  virtual void message(const mav::StatusText& /*text*/) {}
};

// A text the unit sent, and how often.
struct UnitMessage {
  mav::MavSeverity severity = mav::MavSeverity::info;
  std::string text;      // control characters replaced by '?'
  bool complete = true;  // false: a chunk of it was lost on the link
  std::uint64_t times = 0;
};

struct StreamRowCounts {
  std::map<std::uint32_t, std::uint64_t> frames_by_message;  // message id -> frames
  std::uint64_t corrected_flags_from_status = 0;  // no matching raw sample: flags from DRIFTLESS_STATUS
  std::uint64_t corrected_without_flags = 0;      // neither a raw sample nor any status yet: flags 0
  std::uint64_t raw_sequence_gaps = 0;            // raw samples missing by sample_seq
  // The first raw sample's sample_seq: the unit counts from 0 at boot, so this many samples were
  // sent before the first one received (a receiver started late, or the stream's head was lost).
  std::optional<std::uint32_t> first_sample_seq;
  // The end: the last raw sample received, and the frames the unit itself could not send (its
  // latest DRIFTLESS_STATUS.tx_frames_dropped): what a stream lost at its tail.
  std::optional<std::uint32_t> last_sample_seq;
  std::optional<double> last_sample_t_s;
  std::optional<std::uint32_t> unit_tx_frames_dropped;
  std::optional<std::uint32_t> unit_starts;          // the latest STATUS's, when the unit keeps state
  std::optional<std::uint32_t> unit_unclean_starts;
  // The latest DRIFTLESS_STATUS's hardware health counters (they only grow on the unit).
  std::optional<mav::msg::DriftlessStatus> unit_status;
  // The unit's texts, each distinct one once in the order first seen (a unit that cannot start
  // repeats its reason every second); past kMaxDistinctUnitMessages they are only counted.
  static constexpr std::size_t kMaxDistinctUnitMessages = 32;
  std::vector<UnitMessage> unit_messages;
  std::uint64_t unit_messages_not_kept = 0;
};

class StreamRows {
 public:
  explicit StreamRows(RowSink& sink) : sink_(sink) {}

  void on_frame(const mav::Frame& frame);
  // End of stream: the last HIGHRES_IMU can no longer be matched.
  void finish();

  [[nodiscard]] const StreamRowCounts& counts() const { return counts_; }
  [[nodiscard]] const std::optional<BiasRow>& latest_bias() const { return latest_bias_; }
  [[nodiscard]] const std::optional<mav::msg::DriftlessStatus>& latest_status() const { return latest_status_; }
  // time_usec of the newest sample seen (HIGHRES_IMU or raw), for rates on the status line.
  [[nodiscard]] std::optional<std::uint64_t> latest_sample_usec() const { return latest_sample_usec_; }

 private:
  void flush_pending();
  void note_message(const mav::StatusText& text);

  RowSink& sink_;
  StreamRowCounts counts_;
  std::optional<mav::msg::HighresImu> pending_;
  std::optional<BiasRow> latest_bias_;
  std::optional<mav::msg::DriftlessStatus> latest_status_;
  std::optional<std::uint64_t> latest_sample_usec_;
  std::optional<std::uint32_t> last_sample_seq_;
  mav::StatusTextAssembler texts_;
};

}  // namespace driftless::run

#include "receive_summary.hpp"

#include <cstdio>

#include "driftless/firmware/calibration_page.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/message_info.hpp"
#include "driftless/mavlink/status_text.hpp"

namespace driftless::recv {
void summary_line(std::string& text, const char* label, unsigned long long value) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "  %-34s %12llu\n", label, value);
  text += buffer;
}

std::string receive_summary(const mav::ParserStats& stats, const run::StreamRowCounts& counts) {
  std::string text = "frames per message:\n";
  if (counts.frames_by_message.empty()) text += "  (none)\n";
  for (const auto& [id, frames] : counts.frames_by_message) {
    const mav::MessageInfo* info = mav::find_message(mav::dialect_messages, id);
    const std::string name = info != nullptr ? std::string(info->name) : "id " + std::to_string(id);
    summary_line(text, name.c_str(), frames);
  }
  text += "link:\n";
  summary_line(text, "frames delivered", stats.frames_ok);
  summary_line(text, "CRC errors", stats.crc_errors);
  summary_line(text, "length errors", stats.length_errors);
  summary_line(text, "incompatible (unknown flags)", stats.incompatible_frames);
  summary_line(text, "unknown messages", stats.unknown_messages);
  if (stats.unknown_messages > 0) {
    text += "    last unknown: message id " + std::to_string(stats.last_unknown_message_id) + " from system " +
            std::to_string(stats.last_unknown_system_id) + ", component " + std::to_string(stats.last_unknown_component_id) +
            "\n";
  }
  summary_line(text, "MAVLink 1 frames skipped", stats.v1_frames);
  summary_line(text, "bytes dropped", stats.bytes_dropped);
  summary_line(text, "sequence gaps (frames lost)", stats.sequence_gaps);
  if (counts.first_sample_seq) summary_line(text, "raw samples before the first one", *counts.first_sample_seq);
  summary_line(text, "raw samples missing (sample_seq)", counts.raw_sequence_gaps);
  if (counts.last_sample_seq) {
    char at[64];
    std::snprintf(at, sizeof at, "last raw sample (t = %.3f s)", counts.last_sample_t_s.value_or(0.0));
    summary_line(text, at, *counts.last_sample_seq);
  }
  if (counts.unit_tx_frames_dropped) summary_line(text, "frames the unit could not send", *counts.unit_tx_frames_dropped);
  if (counts.unit_starts) {
    summary_line(text, "unit starts", *counts.unit_starts);
    summary_line(text, "  after an unclean end (restarts)", counts.unit_unclean_starts.value_or(0));
  }
  if (counts.unit_status && counts.unit_status->calibration_page != 0) {
    const auto state = static_cast<fw::CalibrationPageState>(counts.unit_status->calibration_page);
    text += std::string("  the unit's calibration page: ") + fw::to_string(state) + "\n";
  }
  if (const auto& st = counts.unit_status) {
    // What the unit's hardware went through, from its latest STATUS: shown once anything happened.
    const std::uint64_t i2c = std::uint64_t{st->i2c_errors[0]} + st->i2c_errors[1];
    const std::uint64_t resets = std::uint64_t{st->sensor_resets[0]} + st->sensor_resets[1];
    const std::uint64_t overflows = std::uint64_t{st->fifo_overflows[0]} + st->fifo_overflows[1];
    if (i2c + resets + overflows + st->servo_errors + st->pwm_i2c_errors + st->pwm_restarts + st->data_ready_timeouts +
            st->data_ready_spurious + st->clock_steps >
        0) {
      text += "  unit health (latest DRIFTLESS_STATUS):\n";
      summary_line(text, "  sensor I2C errors", i2c);
      summary_line(text, "  sensor re-initialisations", resets);
      summary_line(text, "  sensor FIFO overflows", overflows);
      summary_line(text, "  servo commands not taken", st->servo_errors);
      summary_line(text, "  PCA9685 I2C errors", st->pwm_i2c_errors);
      summary_line(text, "  PCA9685 set up again", st->pwm_restarts);
      summary_line(text, "  data-ready timeouts", st->data_ready_timeouts);
      summary_line(text, "  spurious data-ready edges", st->data_ready_spurious);
      summary_line(text, "  clock steps (time re-based)", st->clock_steps);
    }
  }
  if (!counts.unit_messages.empty()) {
    text += "  texts from the unit (STATUSTEXT), each once with how often it came:\n";
    for (const run::UnitMessage& m : counts.unit_messages) {
      const std::string_view severity = mav::to_string(m.severity);
      char head[48];
      std::snprintf(head, sizeof head, "    %.*s, %llu x: ", static_cast<int>(severity.size()), severity.data(),
                    static_cast<unsigned long long>(m.times));
      text += head + m.text + (m.complete ? "" : " [part of it lost on the link]") + "\n";
    }
    if (counts.unit_messages_not_kept > 0) summary_line(text, "  further texts not listed", counts.unit_messages_not_kept);
  }
  summary_line(text, "corrected rows flagged from STATUS", counts.corrected_flags_from_status);
  summary_line(text, "corrected rows without flags", counts.corrected_without_flags);
  return text;
}

}  // namespace driftless::recv

#pragma once
// driftless-recv --command: commands to the unit on the port recv reads, signed with the unit's key
// when recv has one (--signing-key). Each is sent once the unit's HEARTBEAT has named its system
// and component, and again (up to three times, one second apart) until its COMMAND_ACK arrives;
// the outcome of each goes into the summary.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "driftless/hal/serial.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/frame.hpp"
#include "driftless/mavlink/signing.hpp"

namespace driftless::recv {

struct UnitCommand {
  std::string text;  // as given on the command line
  mav::msg::CommandLong message;
};

// NAME[:P1[:P2]]: start_rotation, stop_rotation, reset_filter, set_highres_imu_decimation:N,
// set_raw_bias_decimation:RAW:BIAS. nullopt and `error` for anything else.
[[nodiscard]] std::optional<UnitCommand> parse_unit_command(const std::string& text, std::string& error);
[[nodiscard]] std::string unit_command_names();

class CommandSender {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr int max_attempts = 3;
  static constexpr std::chrono::milliseconds answer_wait{1000};

  CommandSender(std::vector<UnitCommand> commands, const std::optional<mav::SigningKey>& key);

  // Every frame received (before any signature judgement: an ACK is matched only if admitted).
  void on_frame(const mav::Frame& frame, bool admitted);
  // Sends what is due; the status of the port's write (ok when nothing was due).
  hal::StreamResult::Status poll(hal::ByteStream& port, Clock::time_point now);
  [[nodiscard]] bool done() const { return next_ >= commands_.size(); }
  [[nodiscard]] bool any() const { return !commands_.empty(); }
  // One line per command: its outcome.
  [[nodiscard]] std::vector<std::string> outcomes() const;

 private:
  struct State {
    int attempts = 0;
    std::optional<std::uint8_t> result;  // MAV_RESULT from the ACK
    Clock::time_point sent_at{};
  };
  std::vector<UnitCommand> commands_;
  std::vector<State> states_;
  std::size_t next_ = 0;
  std::optional<std::pair<std::uint8_t, std::uint8_t>> unit_;  // system, component
  mav::Encoder encoder_;
  bool signing_ = false;
};

}  // namespace driftless::recv

#include "command_sender.hpp"

#include <array>
#include <charconv>

namespace driftless::recv {
namespace {

// The laptop's identity on the link: a ground station (MAV_COMP_ID_MISSIONPLANNER).
constexpr std::uint8_t kLaptopSystem = 255;
constexpr std::uint8_t kLaptopComponent = 190;
constexpr std::uint8_t kLaptopLinkId = 1;

struct CommandName {
  const char* name;
  mav::DriftlessCommand command;
  int parameters;
};
constexpr std::array<CommandName, 5> kCommands{{
    {"start_rotation", mav::DriftlessCommand::start_rotation, 0},
    {"stop_rotation", mav::DriftlessCommand::stop_rotation, 0},
    {"reset_filter", mav::DriftlessCommand::reset_filter, 0},
    {"set_highres_imu_decimation", mav::DriftlessCommand::set_highres_imu_decimation, 1},
    {"set_raw_bias_decimation", mav::DriftlessCommand::set_raw_bias_decimation, 2},
}};

std::uint64_t unix_time_us() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(now).count());
}

std::string result_name(std::uint8_t result) {
  switch (static_cast<mav::MavResult>(result)) {
    case mav::MavResult::accepted: return "accepted";
    case mav::MavResult::denied: return "denied (the streams would not fit the link, or a parameter is out of range)";
    case mav::MavResult::unsupported: return "unsupported by this unit";
    default: return "answered with MAV_RESULT " + std::to_string(result);
  }
}

}  // namespace

std::string unit_command_names() {
  std::string names;
  for (const CommandName& c : kCommands) {
    if (!names.empty()) names += ", ";
    names += c.name;
    if (c.parameters == 1) names += ":N";
    if (c.parameters == 2) names += ":RAW:BIAS";
  }
  return names;
}

std::optional<UnitCommand> parse_unit_command(const std::string& text, std::string& error) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  while (true) {
    const std::size_t colon = text.find(':', from);
    parts.push_back(text.substr(from, colon == std::string::npos ? std::string::npos : colon - from));
    if (colon == std::string::npos) break;
    from = colon + 1;
  }
  for (const CommandName& c : kCommands) {
    if (parts[0] != c.name) continue;
    if (static_cast<int>(parts.size()) - 1 != c.parameters) {
      error = std::string(c.name) + " takes " + std::to_string(c.parameters) + " parameter(s) after ':'";
      return std::nullopt;
    }
    UnitCommand command{text, {}};
    command.message.command = static_cast<std::uint16_t>(c.command);
    std::array<float*, 2> params{&command.message.param1, &command.message.param2};
    for (int i = 0; i < c.parameters; ++i) {
      const std::string& p = parts[static_cast<std::size_t>(i) + 1];
      unsigned value = 0;
      const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), value);
      if (ec != std::errc{} || end != p.data() + p.size() || value > 65535) {
        error = "'" + p + "' in " + text + " is not a whole number from 0 to 65535";
        return std::nullopt;
      }
      *params[static_cast<std::size_t>(i)] = static_cast<float>(value);
    }
    return command;
  }
  error = "unknown command '" + parts[0] + "' (known: " + unit_command_names() + ")";
  return std::nullopt;
}

CommandSender::CommandSender(std::vector<UnitCommand> commands, const std::optional<mav::SigningKey>& key)
    : commands_(std::move(commands)), states_(commands_.size()), encoder_(kLaptopSystem, kLaptopComponent) {
  if (key) {
    encoder_.enable_signing(*key, kLaptopLinkId, mav::signing_timestamp_from_unix_usec(unix_time_us()));
    signing_ = true;
  }
}

void CommandSender::on_frame(const mav::Frame& frame, bool admitted) {
  if (!admitted) return;
  // The spec: the newest accepted timestamp becomes ours, so a unit whose clock runs ahead of the
  // laptop's does not take our commands for old ones.
  if (signing_ && frame.signature_verified) encoder_.set_signing_time(frame.signing_timestamp + 1);
  if (!unit_ && mav::decode<mav::msg::Heartbeat>(frame)) unit_ = {frame.system_id, frame.component_id};
  if (done()) return;
  const auto ack = mav::decode<mav::msg::CommandAck>(frame);
  if (!ack || ack->command != commands_[next_].message.command || states_[next_].attempts == 0) return;
  if (ack->target_system != 0 && ack->target_system != kLaptopSystem) return;
  states_[next_].result = ack->result;
  ++next_;
}

hal::StreamResult::Status CommandSender::poll(hal::ByteStream& port, Clock::time_point now) {
  if (done() || !unit_) return hal::StreamResult::Status::ok;
  State& state = states_[next_];
  if (state.attempts > 0 && now - state.sent_at < answer_wait) return hal::StreamResult::Status::ok;
  if (state.attempts == max_attempts) {  // no answer to the last attempt either
    ++next_;
    return poll(port, now);
  }
  mav::msg::CommandLong message = commands_[next_].message;
  message.target_system = unit_->first;
  message.target_component = unit_->second;
  message.confirmation = static_cast<std::uint8_t>(state.attempts);
  if (signing_) encoder_.set_signing_time(mav::signing_timestamp_from_unix_usec(unix_time_us()));
  std::array<std::uint8_t, mav::max_frame_length_v2> frame{};
  const std::size_t length = encoder_.encode(message, frame);
  ++state.attempts;
  state.sent_at = now;
  const hal::StreamResult r = port.write(std::span<const std::uint8_t>(frame.data(), length));
  if (r.status == hal::StreamResult::Status::ok && r.bytes != length) return hal::StreamResult::Status::would_block;
  return r.status;
}

std::vector<std::string> CommandSender::outcomes() const {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < commands_.size(); ++i) {
    const State& s = states_[i];
    std::string line = "command " + commands_[i].text + ": ";
    if (s.result) {
      line += result_name(*s.result);
    } else if (s.attempts == 0) {
      line += unit_ ? "not sent (the reception ended first)" : "not sent (no HEARTBEAT from the unit)";
    } else {
      line += "no answer after " + std::to_string(s.attempts) + " attempt(s)";
      line += signing_ ? " (is --signing-key the unit's key, and is the laptop's clock right?)"
                       : " (a unit with a signing key obeys only signed commands: give --signing-key)";
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace driftless::recv

#include "driftless/firmware/command_handler.hpp"

#include <array>
#include <cmath>

#include "driftless/mavlink/dialect.hpp"

namespace driftless::fw {
namespace {

// A decimation parameter: a whole number in [0, max]; -1 when it is not one.
int decimation_parameter(float value, int max) {
  if (!std::isfinite(value) || value < 0.0f || value > static_cast<float>(max) || std::floor(value) != value) return -1;
  return static_cast<int>(value);
}

std::uint8_t result_code(mav::MavResult r) { return static_cast<std::uint8_t>(r); }

}  // namespace

void CommandHandler::require_signatures(const mav::SigningKey& key, std::uint64_t timestamp) {
  parser_.set_signing_key(key);
  has_key_ = true;
  guard_ = mav::ReplayGuard(timestamp);
}

void CommandHandler::poll(hal::ByteStream& link, CommandTarget& target, StreamPublisher& publisher) {
  std::array<std::uint8_t, 256> buffer{};
  for (int chunk = 0; chunk < 16; ++chunk) {  // bounded work per loop iteration
    const hal::StreamResult r = link.read(buffer);
    if (r.status == hal::StreamResult::Status::error) ++counters_.read_errors;
    if (r.status != hal::StreamResult::Status::ok || r.bytes == 0) return;
    parser_.feed(std::span<const std::uint8_t>(buffer.data(), r.bytes),
                 [&](const mav::Frame& frame) { handle(frame, target, publisher); });
  }
}

void CommandHandler::handle(const mav::Frame& frame, CommandTarget& target, StreamPublisher& publisher) {
  const auto command = mav::decode<mav::msg::CommandLong>(frame);
  if (!command) return;  // other messages (a GCS heartbeat, say) need no action
  const mav::SignatureVerdict verdict =
      has_key_ ? mav::judge_signature(frame, guard_) : mav::SignatureVerdict::unsigned_frame;
  signatures_.count(verdict);
  const bool authenticated = verdict == mav::SignatureVerdict::accepted ||
                             (verdict == mav::SignatureVerdict::unsigned_frame && accept_unsigned_);
  if (!authenticated) {
    ++counters_.unauthenticated;
    return;
  }
  if ((command->target_system != 0 && command->target_system != system_id_) ||
      (command->target_component != 0 && command->target_component != component_id_)) {
    ++counters_.not_for_us;
    return;
  }
  mav::MavResult result = mav::MavResult::accepted;
  using C = mav::DriftlessCommand;
  switch (static_cast<C>(command->command)) {
    case C::start_rotation: target.set_rotation_enabled(true); break;
    case C::stop_rotation: target.set_rotation_enabled(false); break;
    case C::reset_filter: target.reset_filter(); break;
    case C::set_highres_imu_decimation: {
      const int d = decimation_parameter(command->param1, 255);
      StreamRates rates = target.stream_rates();
      rates.highres_decimation = d;
      result = d < 0 ? mav::MavResult::denied : (target.set_stream_rates(rates) ? mav::MavResult::accepted : mav::MavResult::denied);
      break;
    }
    case C::set_raw_bias_decimation: {
      const int raw = decimation_parameter(command->param1, 65535);
      const int bias = decimation_parameter(command->param2, 65535);
      StreamRates rates = target.stream_rates();
      rates.raw_decimation = raw;
      rates.bias_decimation = bias;
      result = (raw < 0 || bias < 0) ? mav::MavResult::denied
                                     : (target.set_stream_rates(rates) ? mav::MavResult::accepted : mav::MavResult::denied);
      break;
    }
    default: result = mav::MavResult::unsupported; break;
  }
  if (result == mav::MavResult::accepted) ++counters_.applied;
  else ++counters_.refused;
  publisher.publish_command_ack(command->command, result_code(result), frame.system_id, frame.component_id);
}

}  // namespace driftless::fw

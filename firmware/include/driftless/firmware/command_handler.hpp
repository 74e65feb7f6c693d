#pragma once
// Commands from the laptop arrive as MAVLink COMMAND_LONG on the same link as the stream. Each
// one addressed to us is applied and answered with COMMAND_ACK; malformed frames, unknown
// messages and commands for someone else are counted and otherwise ignored.
//
// Who may command the unit: with a signing key, a command counts only when its MAVLink 2
// signature matches and its timestamp is newer than the last from its stream (the spec's replay
// protection); unsigned ones only if the configuration accepts them. Refused commands get no
// answer (a signature that does not match may as well be noise) and are counted.
#include <cstdint>

#include "driftless/firmware/stream_publisher.hpp"
#include "driftless/hal/serial.hpp"
#include "driftless/mavlink/parser.hpp"

namespace driftless::fw {

class CommandTarget {
 public:
  virtual ~CommandTarget() = default;
  virtual void set_rotation_enabled(bool enabled) = 0;
  virtual void reset_filter() = 0;
  // Returns false when the new rates would not fit the link (the command is then denied).
  virtual bool set_stream_rates(const StreamRates& rates) = 0;
  virtual StreamRates stream_rates() const = 0;
};

struct CommandCounters {
  std::uint32_t applied = 0;
  std::uint32_t refused = 0;      // unsupported command or bad parameter
  std::uint32_t not_for_us = 0;   // addressed to another system or component
  std::uint32_t read_errors = 0;
  std::uint32_t unauthenticated = 0;  // unsigned (when not accepted), replayed or too old
};

class CommandHandler {
 public:
  CommandHandler(std::uint8_t system_id, std::uint8_t component_id) : system_id_(system_id), component_id_(component_id) {}

  // From now on signed commands are checked with `key`; unsigned ones obeyed only if
  // `accept_unsigned`. `timestamp`: the unit's own signing time now.
  void require_signatures(const mav::SigningKey& key, std::uint64_t timestamp);
  // Without a key: whether unsigned commands are obeyed (all commands are unsigned then).
  void set_accept_unsigned(bool accept) { accept_unsigned_ = accept; }
  bool accepts_unsigned() const { return accept_unsigned_; }
  bool checks_signatures() const { return has_key_; }
  // The unit's signing time moves on; an accepted command may move it further (signing_time()).
  void advance_signing_time(std::uint64_t timestamp) { guard_.advance_local_timestamp(timestamp); }
  std::uint64_t signing_time() const { return guard_.local_timestamp(); }

  // Reads what the link has now (never blocks) and acts on every complete command.
  void poll(hal::ByteStream& link, CommandTarget& target, StreamPublisher& publisher);

  const mav::ParserStats& parser_stats() const { return parser_.stats(); }
  const CommandCounters& counters() const { return counters_; }
  const mav::SignatureCounts& signatures() const { return signatures_; }
  // Commands and frames refused for want of a valid signature, as STATUS reports them.
  std::uint32_t unauthenticated_total() const {
    return static_cast<std::uint32_t>(counters_.unauthenticated + parser_.stats().signature_errors);
  }

 private:
  void handle(const mav::Frame& frame, CommandTarget& target, StreamPublisher& publisher);

  std::uint8_t system_id_;
  std::uint8_t component_id_;
  mav::Parser parser_;
  CommandCounters counters_;
  bool has_key_ = false;
  bool accept_unsigned_ = true;
  mav::ReplayGuard guard_;
  mav::SignatureCounts signatures_;
};

}  // namespace driftless::fw

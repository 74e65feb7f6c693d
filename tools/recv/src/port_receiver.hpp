#pragma once
// Receiving from a serial port or pseudo-terminal until SIGINT/SIGTERM, the --duration wall time,
// the sender going quiet for --idle-timeout, or the port closing.
#include <optional>
#include <string>

#include "driftless/mavlink/parser.hpp"
#include "command_sender.hpp"
#include "run_recorder.hpp"
#include "reception_view.hpp"
#include "signature_gate.hpp"

namespace driftless::recv {

struct PortOptions {
  std::string device;
  int baud = 921600;
  double duration_s = 0.0;      // 0: no limit
  double idle_timeout_s = 5.0;  // 0: wait for ever
};

struct PortResult {
  mav::ParserStats stats;
  std::string end_reason;
  std::optional<std::string> error;  // the port could not be opened or failed
};

// Frames the gate refuses are counted there and not recorded; `commands` are sent on the port.
PortResult receive_from_port(const PortOptions& options, RunRecorder& recorder, ReceptionView& view, SignatureGate& gate,
                             CommandSender& commands);

}  // namespace driftless::recv

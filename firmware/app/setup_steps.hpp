#pragma once
// The program's set-up, step by step, before anything moves: the configuration, the calibration,
// the simulated scenario and the laptop link. Each step refuses what cannot work with a cli::Stop
// that says what to change.
#include <memory>
#include <optional>

#include "command_line.hpp"
#include "unit_state.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/hal/posix/serial_port.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "paced_stream.hpp"

namespace driftless::app {

// --config or the built-in defaults, with --baud applied.
fw::UnitConfig load_unit_config(const Options& options);

// --calibration, [calibration] file or --uncalibrated, applied to `config`.
fw::CalibrationChoice apply_calibration(const Options& options, fw::UnitConfig& config);

// The simulated scenario (none on hardware). Fills in the scenario's length when --duration is
// not given, and refuses options that mean nothing on the chosen unit.
std::optional<sim::Scenario> choose_scenario(Options& options);

// The serial link to the laptop, if any. On the simulated unit writes wait for the reader (a pty
// reader cannot keep up with a simulation), on hardware they never do.
class Link {
 public:
  hal::ByteStream* stream() { return stream_; }
  std::uint64_t stalls() const { return paced_ ? paced_->stalls() : 0; }

 private:
  friend Link open_link(const Options&, const fw::UnitConfig&);
  std::unique_ptr<hal::posix::SerialPort> port_;
  std::unique_ptr<PacedStream> paced_;
  hal::ByteStream* stream_ = nullptr;
};

// Refuses a configuration the link cannot carry before anything starts; prints a pty's path.
Link open_link(const Options& options, const fw::UnitConfig& config);

// The unit's start record (unit_state.hpp) from --state-dir or $STATE_DIRECTORY; none without either.
std::optional<UnitStateFile> open_unit_state(const Options& options);

}  // namespace driftless::app

#pragma once
// The unit the program drives: the simulated one (a scenario composed by simboard::SimBoard, with
// its truth for --truth and the summary) or a hardware board (--hal linux / mcp2221).
#include <memory>
#include <optional>

#include "command_line.hpp"
#include "driftless/firmware/superloop.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_board/truth_recorder.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "hardware_board.hpp"
#include "truth_window.hpp"

namespace driftless::app {

class Unit {
 public:
  fw::Board board(hal::ByteStream* link);
  hal::MonotonicClock& clock() { return *clock_; }
  bool simulated() const { return sim_ != nullptr; }
  // The simulated unit's truth (null on hardware).
  const TruthWindow* truth() const { return window_.get(); }

  // After the loop started: truth rows count from its boot, the summary's window from `window_from_s`.
  void loop_started(const fw::Superloop& loop, double window_from_s);
  // Closes the truth file; throws csv::CsvError if writing it failed.
  void close_truth();

 private:
  friend Unit open_unit(const Options&, const std::optional<sim::Scenario>&, const fw::UnitConfig&);
  std::unique_ptr<simboard::SimBoard> sim_;
  std::unique_ptr<simboard::TruthRecorder> truth_csv_;
  std::unique_ptr<TruthWindow> window_;
  std::unique_ptr<HardwareBoard> hardware_;
  hal::MonotonicClock* clock_ = nullptr;
};

// The simulated unit of `scenario`, or the hardware of --hal. Throws cli::Stop when the hardware
// does not answer or the truth file cannot be created.
Unit open_unit(const Options& options, const std::optional<sim::Scenario>& scenario, const fw::UnitConfig& config);

}  // namespace driftless::app

#pragma once
// The program's run, step by step, once the unit and the link are open: the recording, the start,
// the loop until the time is up or a signal says stop, and closing every output.
#include <chrono>
#include <memory>

#include "command_line.hpp"
#include "driftless/firmware/superloop.hpp"
#include "tlog_recorder.hpp"
#include "unit.hpp"
#include "unit_state.hpp"

namespace driftless::app {

// --record: every encoded frame into a tlog, stamped with unit time on the simulated unit and wall
// time on hardware. Null without --record.
std::unique_ptr<TlogRecorder> attach_recorder(const Options& options, fw::Superloop& loop, Unit& unit);

// Brings the unit up; throws cli::Stop{kBadInput} saying what to check when it does not answer.
void start_unit(const Options& options, fw::Superloop& loop, Unit& unit);

// Iterates the loop until --duration of unit time has passed or SIGINT/SIGTERM arrived, with a
// progress line on a terminal. Returns the wall-clock seconds it took.
// How long the loop may go without completing an iteration (--loop-deadline, or the HAL's default).
std::chrono::milliseconds loop_deadline(const Options& options);
// `state`: the unit's state file, to which the loop's signing time is saved while it runs.
double run_until_done(const Options& options, fw::Superloop& loop, Unit& unit, UnitStateFile* state);

// Hands the link what is still queued and closes the recording and the truth file. Returns the
// exit status: 1 if an output could not be completed (each failure is reported).
int close_outputs(const Options& options, fw::Superloop& loop, Unit& unit, TlogRecorder* recorder);

}  // namespace driftless::app

// driftless: the firmware of the rotating dual-IMU unit. The same loop runs on the simulated unit
// (the default) and, with --hal linux or --hal mcp2221, on real chips.
#include <fmt/format.h>

#include "command_line.hpp"
#include "driftless/cli/cli.hpp"
#include "driftless/firmware/superloop.hpp"
#include "run_steps.hpp"
#include "run_summary.hpp"
#include "setup_steps.hpp"
#include "unit.hpp"
#include "unit_state.hpp"

namespace {

using namespace driftless;

std::string run_title(const app::Options& o) {
  if (!o.simulated()) return "--hal " + o.hal;
  return fmt::format("{} scenario, {} sensors, seed {}{}", o.scenario, o.preset, o.seed,
                     o.unit_seed ? fmt::format(", unit seed {}", *o.unit_seed) : std::string());
}

int run_firmware(app::Options& options) {
  fw::UnitConfig config = app::load_unit_config(options);
  const fw::CalibrationChoice calibration = app::apply_calibration(options, config);
  const std::optional<sim::Scenario> scenario = app::choose_scenario(options);
  app::Link link = app::open_link(options, config);
  app::Unit unit = app::open_unit(options, scenario, config);

  fw::Superloop loop(unit.board(link.stream()), config);
  std::optional<app::UnitStateFile> state = app::open_unit_state(options);
  if (state) {
    loop.set_start_record(state->record().starts, state->record().unclean_starts);
    if (state->record().signing_timestamp > 0)
      loop.set_signing_floor(state->record().signing_timestamp + app::kSigningRestartMarginTicks);
  }
  app::OutputAverager averager(options.duration_s > 0 ? options.duration_s / 2.0 : 1e300);
  loop.set_observer(&averager);
  const std::unique_ptr<app::TlogRecorder> recorder = app::attach_recorder(options, loop, unit);
  app::start_unit(options, loop, unit);
  const double wall_s = app::run_until_done(options, loop, unit, state ? &*state : nullptr);
  const int status = app::close_outputs(options, loop, unit, recorder.get());
  if (state) state->mark_clean_end(loop.signing_time_in_use());

  app::RunFacts facts;
  facts.title = run_title(options);
  facts.unit_seconds = hal::to_seconds(unit.clock().now() - loop.boot_time());
  facts.wall_seconds = wall_s;
  facts.calibration = calibration.description;
  facts.frames_recorded = recorder ? recorder->records() : 0;
  facts.link_stalls = link.stalls();
  std::fputs(app::format_summary(facts, loop, averager, unit.truth()).c_str(), stdout);
  return status;
}

}  // namespace

constexpr const char* kDescription = "driftless: firmware of the DriftLess rotating dual-IMU unit (simulated unit by default)";

int main(int argc, char** argv) {
  return cli::run_main<app::Options>("driftless", kDescription, argc, argv, app::describe_command_line, run_firmware);
}

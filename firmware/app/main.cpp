// driftless: the firmware of the rotating dual-IMU unit. The same loop runs on the simulated unit
// (the default) and, with --hal linux or --hal mcp2221, on real chips.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>

#include "driftless/csv/csv_error.hpp"
#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/config_file.hpp"
#include "driftless/firmware/superloop.hpp"
#include "driftless/hal/posix/serial_port.hpp"
#include "paced_stream.hpp"
#include "run_summary.hpp"
#include "sim_board.hpp"
#include "tlog_recorder.hpp"
#ifdef DRIFTLESS_HAVE_HARDWARE
#include "hardware_board.hpp"
#endif

namespace {

volatile std::sig_atomic_t g_stop = 0;
void request_stop(int) { g_stop = 1; }

struct Options {
  std::string hal = "sim";
  std::string config_path;
  std::string scenario = "lab";
  std::string preset = "datasheet";
  double duration_s = -1.0;
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> unit_seed;
  std::string serial = "none";
  int baud = 0;
  std::string record_path;
  std::string truth_path;
  std::string calibration_path;
  bool uncalibrated = false;
  bool quiet = false;
};

int fail(const std::string& message, int code = 2) {
  std::fprintf(stderr, "driftless: %s\n", message.c_str());
  return code;
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (auto n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

void print_progress(double unit_s, double duration_s, const driftless::fw::Superloop& loop, double wall_s) {
  std::fprintf(stderr, "\r  %8.1f / %.0f s   %9llu samples   %9llu frames   %llu dropped   %5.0fx real time ", unit_s, duration_s,
               static_cast<unsigned long long>(loop.counters().pairs),
               static_cast<unsigned long long>(loop.publisher().frames_encoded()),
               static_cast<unsigned long long>(loop.tx().frames_dropped() + loop.pairer().unpaired_drops()),
               wall_s > 0 ? unit_s / wall_s : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace driftless;
  Options o;
  CLI::App cli{"driftless: firmware of the DriftLess rotating dual-IMU unit (simulated unit by default)"};
  cli.footer(
      "Examples:\n"
      "  driftless --scenario lab --duration 600 --uncalibrated --record run.tlog --truth truth.csv\n"
      "  driftless --scenario calibration-rig --uncalibrated --record cal.tlog   # then driftless-calibrate cal.tlog\n"
      "  driftless --scenario lab --calibration calibration.toml\n"
      "  driftless --serial pty          # then: driftless-recv /dev/pts/N --out run/\n"
      "  driftless --hal linux --config /etc/driftless/driftless.toml --serial /dev/ttyS0");
  cli.add_option("--hal", o.hal, "sim (default), linux (i2c-dev, libgpiod, sysfs PWM) or mcp2221 (USB bridge)")
      ->check(CLI::IsMember({"sim", "linux", "mcp2221"}));
  cli.add_option("--config", o.config_path, "unit configuration file (TOML); built-in defaults when absent");
  cli.add_option("--scenario", o.scenario, "simulated situation: " + join(sim::scenario_names()));
  cli.add_option("--preset", o.preset, "simulated sensor grade: " + join(sim::preset_names()));
  cli.add_option("--duration", o.duration_s, "seconds of unit time (simulated: the scenario's length; hardware: forever)");
  cli.add_option("--seed", o.seed, "seed of the simulated unit (same seed, same bytes)");
  cli.add_option("--unit-seed", o.unit_seed,
                 "simulated unit only: draw the unit's fixed errors from this seed and the noise from --seed, so a "
                 "calibration run and a later run are the same unit (default: both from --seed)");
  cli.add_option("--serial", o.serial, "none, pty (creates one and prints its path) or a serial device");
  cli.add_option("--baud", o.baud, "serial baud rate (overrides link.baud)");
  cli.add_option("--record", o.record_path, "write the stream as a MAVLink tlog");
  cli.add_option("--truth", o.truth_path, "simulated unit only: write the ground truth CSV");
  cli.add_option("--calibration", o.calibration_path, "calibration file from driftless-calibrate (overrides [calibration] file)");
  cli.add_flag("--uncalibrated", o.uncalibrated, "run without a calibration on purpose (nominal scale, g-sensitivity, end points)");
  cli.add_flag("--quiet", o.quiet, "no progress line");
  CLI11_PARSE(cli, argc, argv);

  fw::UnitConfig config;
  if (!o.config_path.empty()) {
    const fw::ConfigLoad load = fw::load_config_file(o.config_path);
    for (const auto& issue : load.issues) std::fprintf(stderr, "%s\n", fw::format_issue(issue).c_str());
    if (!load.config) return fail(fmt::format("{} has {} problem(s); nothing was started", o.config_path, load.issues.size()));
    config = *load.config;
  }
  if (o.baud != 0) config.link.baud = o.baud;
  const fw::CalibrationChoice calibration = fw::choose_calibration(config, o.calibration_path, o.uncalibrated);
  if (!calibration.ok) {
    for (std::size_t i = 0; i + 1 < calibration.errors.size(); ++i) std::fprintf(stderr, "%s\n", calibration.errors[i].c_str());
    return fail(calibration.errors.back());
  }
  const bool simulated = o.hal == "sim";
  if (!simulated && !o.truth_path.empty()) return fail("--truth exists only for the simulated unit (--hal sim)");
  if (!simulated && o.unit_seed) return fail("--unit-seed exists only for the simulated unit (--hal sim)");

  std::optional<sim::Scenario> scenario;
  if (simulated) {
    const auto preset = sim::preset_by_name(o.preset);
    if (!preset) return fail("unknown --preset '" + o.preset + "'; choose one of " + join(sim::preset_names()));
    scenario = sim::make_scenario(o.scenario, *preset);
    if (!scenario) return fail("unknown --scenario '" + o.scenario + "'; choose one of " + join(sim::scenario_names()));
    if (o.duration_s < 0.0) o.duration_s = scenario->default_duration_s;
    scenario->unit.unit_seed = o.unit_seed;
  }
  if (o.duration_s == 0.0 && simulated) return fail("--duration must be positive for the simulated unit");

  // The link: refuse a configuration it cannot carry before anything starts.
  std::unique_ptr<hal::posix::SerialPort> port;
  std::unique_ptr<app::PacedStream> paced;
  hal::ByteStream* link = nullptr;
  if (o.serial != "none") {
    const fw::LinkCheck budget = fw::check_link_budget(config.estimator.sample_rate_hz, fw::stream_rates_from(config),
                                                        config.link.status_rate_hz, config.link.baud);
    if (!budget.fits) {
      return fail(fmt::format("the stream does not fit {} baud:\n{}Lower link.highres_decimation / link.raw_decimation / "
                              "link.bias_rate_hz, or raise --baud.",
                              config.link.baud, budget.report));
    }
    std::string error;
    port = o.serial == "pty" ? hal::posix::SerialPort::open_pty(error) : hal::posix::SerialPort::open_device(o.serial, config.link.baud, error);
    if (!port) return fail(error);
    if (o.serial == "pty") {
      std::printf("serial: pty %s\n", port->slave_path().c_str());
      std::fflush(stdout);
    }
    if (simulated) {
      paced = std::make_unique<app::PacedStream>(*port, 5000);
      link = paced.get();
    } else {
      link = port.get();
    }
  }

  std::unique_ptr<app::SimBoard> sim_board;
  fw::Board board;
#ifdef DRIFTLESS_HAVE_HARDWARE
  std::unique_ptr<app::HardwareBoard> hardware;
#endif
  try {
    if (simulated) {
      sim_board = std::make_unique<app::SimBoard>(*scenario, config, o.seed);
      if (!o.truth_path.empty()) sim_board->record_truth(o.truth_path);
      board = sim_board->board();
    } else {
#ifdef DRIFTLESS_HAVE_HARDWARE
      std::string error;
      hardware = app::open_hardware_board(o.hal, config, error);
      if (!hardware) return fail(error, 1);
      board = hardware->board();
      std::fprintf(stderr, "driftless: %s\n", hardware->describe().c_str());
#else
      return fail("this build has no hardware backends (--hal " + o.hal + "); build with libgpiod and hidapi present");
#endif
    }
  } catch (const csv::CsvError& e) {
    return fail(e.what(), 1);
  }
  board.link = link;

  fw::Superloop loop(board, config);
  app::OutputAverager averager(o.duration_s > 0 ? o.duration_s / 2.0 : 1e300);
  loop.set_observer(&averager);
  std::unique_ptr<app::TlogRecorder> recorder;
  if (!o.record_path.empty()) {
    hal::MonotonicClock& clock = *board.clock;
    std::function<std::uint64_t()> stamp;
    if (simulated) {
      stamp = [&clock, &loop] { return static_cast<std::uint64_t>(std::max<hal::TimeNs>(0, clock.now() - loop.boot_time()) / 1000); };
    } else {
      stamp = [] {
        return static_cast<std::uint64_t>(
            std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
      };
    }
    recorder = std::make_unique<app::TlogRecorder>(o.record_path, stamp);
    if (!recorder->ok()) return fail("cannot write " + o.record_path, 1);
    loop.set_frame_sink(recorder.get());
  }

  std::string error;
  if (!loop.start(error)) return fail(error, 1);
  if (sim_board) {
    sim_board->set_boot_time(loop.boot_time());
    sim_board->start_truth_window(o.duration_s / 2.0);
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  const bool show_progress = !o.quiet && isatty(STDERR_FILENO) != 0;
  double next_progress_s = 0.5;
  hal::MonotonicClock& clock = *board.clock;
  const hal::TimeNs end = o.duration_s > 0.0 ? loop.boot_time() + hal::from_seconds(o.duration_s) : INT64_MAX;
  while (g_stop == 0 && clock.now() < end) {
    loop.iterate();
    if (show_progress && wall_seconds() >= next_progress_s) {
      next_progress_s += 0.5;
      print_progress(hal::to_seconds(clock.now() - loop.boot_time()), o.duration_s, loop, wall_seconds());
    }
  }
  if (show_progress) std::fprintf(stderr, "\n");
  const bool drained = loop.drain_link();

  int status = 0;
  if (recorder && !recorder->close()) status = fail("writing " + o.record_path + " failed (disk full?); the recording is incomplete", 1);
  try {
    if (sim_board) sim_board->close_truth();
  } catch (const csv::CsvError& e) {
    status = fail(e.what(), 1);
  }
  if (!drained) std::fprintf(stderr, "driftless: the link did not take the last %zu queued bytes\n", loop.tx().queued_bytes());

  app::RunFacts facts;
  facts.title = simulated ? fmt::format("{} scenario, {} sensors, seed {}{}", o.scenario, o.preset, o.seed,
                                        o.unit_seed ? fmt::format(", unit seed {}", *o.unit_seed) : std::string())
                          : "--hal " + o.hal;
  facts.unit_seconds = hal::to_seconds(clock.now() - loop.boot_time());
  facts.wall_seconds = wall_seconds();
  facts.calibration = calibration.description;
  facts.frames_recorded = recorder ? recorder->records() : 0;
  facts.link_stalls = paced ? paced->stalls() : 0;
  std::fputs(app::format_summary(facts, loop, averager, sim_board.get()).c_str(), stdout);
  return status;
}

#include "command_line.hpp"

#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "fault_option.hpp"

namespace driftless::app {

void describe_command_line(CLI::App& cli, Options& o) {
  cli.footer(
      "Examples:\n"
      "  driftless --scenario lab --duration 600 --uncalibrated --record run.tlog --truth truth.csv\n"
      "  driftless --scenario calibration-rig --uncalibrated --record cal.tlog   # then driftless-calibrate cal.tlog\n"
      "  driftless --scenario lab --calibration calibration.toml\n"
      "  driftless --scenario lab --uncalibrated --duration 60 --fault servo_stall@20:10:2 --fault stuck_data@30\n"
      "  driftless --serial pty --uncalibrated   # then: driftless-recv /dev/pts/N --out run/\n"
      "  driftless --hal linux --config /etc/driftless/driftless.toml --serial /dev/ttyS0");
  cli.add_option("--hal", o.hal, "sim (default), linux (i2c-dev, libgpiod, sysfs PWM) or mcp2221 (USB bridge)")
      ->check(CLI::IsMember({"sim", "linux", "mcp2221"}));
  cli.add_option("--config", o.config_path, "unit configuration file (TOML); built-in defaults when absent");
  cli.add_option("--scenario", o.scenario, "simulated situation: " + cli::join(sim::scenario_names()));
  cli.add_option("--preset", o.preset, "simulated sensor grade: " + cli::join(sim::preset_names()));
  // Defaults that are not a value (a scenario's length, the config's baud, no faults) are said in words.
  cli.add_option("--duration", o.duration_s, "seconds of unit time (simulated: the scenario's length; hardware: forever)")
      ->default_str("")
      ->check(cli::positive_number());
  cli.add_option("--seed", o.seed, "seed of the simulated unit (same seed, same bytes)");
  cli.add_option("--unit-seed", o.unit_seed,
                 "simulated unit only: draw the unit's fixed errors from this seed and the noise from --seed, so a "
                 "calibration run and a later run are the same unit (default: both from --seed)");
  cli.add_option("--serial", o.serial, "none, pty (creates one and prints its path) or a serial device");
  cli.add_option("--baud", o.baud, "serial baud rate (overrides link.baud)")->default_str("");
  cli.add_option("--record", o.record_path, "write the stream as a MAVLink tlog");
  cli.add_option("--truth", o.truth_path, "simulated unit only: write the ground truth CSV");
  cli.add_option("--calibration", o.calibration_path, "calibration file from driftless-calibrate (overrides [calibration] file)");
  cli.add_option("--signing-key", o.signing_key_path,
                 "MAVLink signing key file (64 hex digits; overrides link.signing_key_file): the unit signs its "
                 "stream and obeys only commands signed with it");
  cli.add_option("--loop-deadline", o.loop_deadline_s,
                 "seconds without a completed loop iteration after which the program ends with status 70 so that "
                 "its service restarts it (default 2 on hardware, 10 on the simulated unit, whose pty link may wait "
                 "5 s for a slow reader)")
      ->default_str("")
      ->check(cli::positive_number());
  cli.add_option("--state-dir", o.state_dir,
                 "folder where the unit counts its starts and unclean ends, reported in DRIFTLESS_STATUS (default: "
                 "$STATE_DIRECTORY, which the board's service sets; none otherwise)")
      ->default_str("");
  cli.add_flag("--uncalibrated", o.uncalibrated, "run without a calibration on purpose (nominal scale, g-sensitivity, end points)");
  cli.add_flag("--quiet", o.quiet, "no progress line");
  cli.add_option("--fault", o.faults,
                 "simulated unit only, repeatable: inject KIND@T[:D[:TARGET]] at T s for D s into sensor/servo TARGET "
                 "(1, 2 or both, default 1); KIND: " + fault_kind_names() + ". A [[fault]] table in --config sets every parameter "
                 "(docs/firmware.md)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check([](const std::string& spec) {
        std::string error;
        return parse_fault(spec, error) ? std::string{} : error;
      });
}

}  // namespace driftless::app

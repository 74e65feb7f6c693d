#include "setup_steps.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "driftless/cli/cli.hpp"
#include "fault_option.hpp"
#include "fault_table.hpp"
#include "driftless/cli/unit_config_step.hpp"
#include "driftless/firmware/link_report.hpp"
#include "driftless/firmware/signing_key_file.hpp"
#include "driftless/firmware/stream_publisher.hpp"

namespace driftless::app {
namespace {

constexpr const char* kProgram = "driftless";
constexpr int kPacedWriteTimeoutMs = 5000;

}  // namespace

fw::UnitConfig load_unit_config(const Options& o) {
  fw::UnitConfig config = cli::unit_config_or_stop(kProgram, o.config_path);
  if (o.baud != 0) config.link.baud = o.baud;
  if (!o.signing_key_path.empty()) {
    const fw::SigningKeyLoad key = fw::load_signing_key_file(o.signing_key_path);
    if (!key.key) throw cli::Stop{cli::kBadInput, "--signing-key: " + key.error};
    config.link.signing_key = key.key;
  }
  // On hardware anyone on the link could otherwise stop the rotation: without a key, commands are
  // refused unless the configuration accepts unsigned ones on purpose.
  if (!o.simulated() && !config.link.signing_key && !config.link.accept_unsigned_commands) {
    config.link.accept_unsigned_commands = false;
    std::fprintf(stderr,
                 "driftless: no signing key: commands from the link are refused (give --signing-key or "
                 "link.signing_key_file; link.accept_unsigned_commands = true obeys anyone's)\n");
  }
  return config;
}

fw::CalibrationChoice apply_calibration(const Options& o, fw::UnitConfig& config) {
  fw::CalibrationChoice calibration = fw::choose_calibration(config, o.calibration_path, o.uncalibrated);
  if (!calibration.ok) {
    for (std::size_t i = 0; i + 1 < calibration.errors.size(); ++i) std::fprintf(stderr, "%s\n", calibration.errors[i].c_str());
    throw cli::Stop{cli::kBadCommandLine, calibration.errors.back()};
  }
  return calibration;
}

std::optional<sim::Scenario> choose_scenario(Options& o) {
  if (!o.simulated()) {
    if (!o.truth_path.empty()) throw cli::Stop{cli::kBadCommandLine, "--truth exists only for the simulated unit (--hal sim)"};
    if (o.unit_seed) throw cli::Stop{cli::kBadCommandLine, "--unit-seed exists only for the simulated unit (--hal sim)"};
    if (!o.faults.empty()) throw cli::Stop{cli::kBadCommandLine, "--fault exists only for the simulated unit (--hal sim)"};
    if (!o.config_path.empty()) {
      // Well formed or not: a hardware unit's configuration has no business with them.
      const FaultTableLoad tables = load_fault_tables_file(o.config_path);
      if (!tables.faults.empty() || !tables.issues.empty())
        throw cli::Stop{cli::kBadCommandLine, o.config_path + ": [[fault]] tables exist only for the simulated unit (--hal sim)"};
    }
    return std::nullopt;
  }
  const auto preset = sim::preset_by_name(o.preset);
  if (!preset)
    throw cli::Stop{cli::kBadCommandLine, "unknown --preset '" + o.preset + "'; choose one of " + cli::join(sim::preset_names())};
  std::optional<sim::Scenario> scenario = sim::make_scenario(o.scenario, *preset);
  if (!scenario)
    throw cli::Stop{cli::kBadCommandLine,
                    "unknown --scenario '" + o.scenario + "'; choose one of " + cli::join(sim::scenario_names())};
  if (o.duration_s < 0.0) o.duration_s = scenario->default_duration_s;
  scenario->unit.unit_seed = o.unit_seed;
  if (!o.config_path.empty()) {
    const FaultTableLoad tables = load_fault_tables_file(o.config_path);
    if (!tables.issues.empty()) {
      for (const fw::ConfigIssue& issue : tables.issues) cli::report(kProgram, fw::format_issue(issue));
      throw cli::Stop{cli::kBadCommandLine, fmt::format("{} has {} problem(s) in its [[fault]] tables; nothing was done",
                                                        o.config_path, tables.issues.size())};
    }
    scenario->unit.faults.insert(scenario->unit.faults.end(), tables.faults.begin(), tables.faults.end());
  }
  for (const std::string& spec : o.faults) {
    std::string error;
    const std::optional<sim::Fault> fault = parse_fault(spec, error);
    if (!fault) throw cli::Stop{cli::kBadCommandLine, "--fault " + error};  // the option's check refuses it first
    scenario->unit.faults.push_back(*fault);
  }
  return scenario;
}

std::optional<UnitStateFile> open_unit_state(const Options& o) {
  std::string dir = o.state_dir;
  if (dir.empty()) {
    const char* from_systemd = std::getenv("STATE_DIRECTORY");  // ':'-separated when several
    if (from_systemd != nullptr) dir = std::string(from_systemd).substr(0, std::string(from_systemd).find(':'));
  }
  if (dir.empty()) return std::nullopt;
  std::string warning;
  std::string error;
  std::optional<UnitStateFile> state = UnitStateFile::start(dir, warning, error);
  if (!state) throw cli::Stop{cli::kBadInput, "--state-dir: " + error};
  if (!warning.empty()) cli::report(kProgram, "warning: " + warning);
  if (state->record().previous_run_unclean) {
    std::fprintf(stderr, "driftless: the previous run did not end cleanly (start %u, %u of them after an unclean end)\n",
                 state->record().starts, state->record().unclean_starts);
  }
  return state;
}

Link open_link(const Options& o, const fw::UnitConfig& config) {
  Link link;
  if (o.serial == "none") return link;
  const fw::StreamRates rates = fw::stream_rates_from(config);
  const bool is_signed = config.link.signing_key.has_value();
  if (!fw::link_fits(config.estimator.sample_rate_hz, rates, config.link.status_rate_hz, config.link.baud, is_signed)) {
    const fw::UnitStreams streams =
        fw::unit_streams(config.estimator.sample_rate_hz, rates, config.link.status_rate_hz, is_signed);
    throw cli::Stop{cli::kBadCommandLine,
                    fmt::format("the stream does not fit {} baud:\n{}Lower link.highres_decimation / link.raw_decimation / "
                                "link.bias_rate_hz, or raise --baud.",
                                config.link.baud, fw::describe_link_budget(streams, static_cast<std::uint32_t>(config.link.baud)))};
  }
  std::string error;
  link.port_ = o.serial == "pty" ? hal::posix::SerialPort::open_pty(error)
                                 : hal::posix::SerialPort::open_device(o.serial, config.link.baud, error);
  if (!link.port_) throw cli::Stop{cli::kBadCommandLine, error};
  if (o.serial == "pty") {
    std::printf("serial: pty %s\n", link.port_->slave_path().c_str());
    std::fflush(stdout);
  }
  if (o.simulated()) {
    link.paced_ = std::make_unique<PacedStream>(*link.port_, kPacedWriteTimeoutMs);
    link.stream_ = link.paced_.get();
  } else {
    link.stream_ = link.port_.get();
  }
  return link;
}

}  // namespace driftless::app

// driftless-bench: how much bias is left. Runs the real superloop on the simulated unit over the
// scenarios, presets and seeds asked for, scores the output against the truth, against an oracle
// estimator on the same samples and against the baselines, and writes a markdown report, JSON and
// Allan-deviation plots. A benchmark: it prints figures and never passes or fails on them.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <variant>
#include <vector>

#include "bench_report.hpp"
#include "bench_run.hpp"
#include "bench_summary.hpp"
#include "calibration_runs.hpp"
#include "fault_campaign.hpp"
#include "link_errors.hpp"
#include "parallel_for.hpp"
#include "driftless/cli/cli.hpp"
#include "driftless/cli/number_checks.hpp"
#include "driftless/cli/unit_config_step.hpp"
#include "oracle_fitted.hpp"
#include "world_variants.hpp"

namespace {

using namespace driftless;

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The calibration-rig run of unit N has run seed N + this: the same unit, other noise.
constexpr std::uint64_t kRigSeedOffset = 1'000'000;

constexpr const char* kProgram = "driftless-bench";

// A refusal of what the command line asked for.
cli::Stop bad_request(const std::string& message) { return cli::Stop{cli::kBadCommandLine, "error: " + message}; }

// The scenario shortened by `scale`; a thermal ramp is compressed with it (so a short run still
// sees the whole 20 → 45 °C), and a run with a fault always lasts 10 min past the fault.
sim::Scenario scaled_scenario(sim::Scenario s, double scale, double& duration_s) {
  duration_s = s.default_duration_s * scale;
  if (auto* ramp = std::get_if<sim::TemperatureRamp>(&s.unit.world.temperature)) ramp->duration_s *= scale;
  for (const sim::Fault& f : s.unit.faults) duration_s = std::max(duration_s, hal::to_seconds(f.at) + 600.0);
  return s;
}

struct Settings {
  std::string scenarios = "lab,thermal,flight,shock";
  std::string presets = "datasheet,ideal";
  std::string variants = "none";
  std::string calibrations = "none,fit";
  int seeds = 10;
  std::uint64_t first_seed = 1;
  double scale = 1.0;
  double converged_after_s = 300.0;
  int jobs = 2;
  bool no_single = false;
  bool no_plot = false;
  std::string out_dir = "bench-out";
  std::string config_path;  // empty: the firmware's defaults
  std::string oracle_fitted;  // comma-separated terms the oracle takes from the fitted calibration
  fw::UnitConfig firmware;
  std::string command;  // as typed, for the report
  std::vector<std::string> modes;
  std::string link_errors;  // comma-separated bit-error rates: the link-error measurement instead
  std::string faults;       // comma-separated fault kinds ("all"): the fault campaign instead

  bool want_fit() const { return std::find(modes.begin(), modes.end(), "fit") != modes.end(); }
};

void describe_command_line(CLI::App& app, Settings& s) {
  app.add_option("--scenarios", s.scenarios, "comma-separated scenarios (lab, thermal, flight, shock, turntable)");
  app.add_option("--presets", s.presets, "comma-separated sensor presets (datasheet, real_part, ideal)");
  app.add_option("--variants", s.variants, "comma-separated error-source experiments (none, no_g_sensitivity, ...)");
  app.add_option("--calibration", s.calibrations,
                 "comma-separated: none (uncalibrated firmware), fit (calibrated from a calibration-rig run of the same unit)");
  app.add_option("--seeds", s.seeds, "seeds per case")->check(CLI::Range(1, 1000));
  app.add_option("--first-seed", s.first_seed, "the first seed; the others follow it");
  app.add_option("--duration-scale", s.scale, "fraction of each scenario's default duration")->check(cli::number_between(0.01, 10.0));
  app.add_option("--converged-after", s.converged_after_s, "seconds after start from which residuals and NEES count")
      ->check(cli::non_negative_number());
  app.add_option("--jobs", s.jobs, "runs in parallel")->check(CLI::Range(1, 64));
  app.add_flag("--no-single", s.no_single, "skip the single-IMU baseline runs");
  app.add_flag("--no-plot", s.no_plot, "do not draw the Allan-deviation plots");
  app.add_option("--out", s.out_dir, "folder for bench.md, bench.json and the plots");
  app.add_option("--config", s.config_path,
                 "the unit configuration the scored runs use (the firmware's defaults without it; the calibration-rig "
                 "runs always use the defaults)");
  std::string terms;
  for (const auto& t : bench::oracle_fitted_terms()) terms += fmt::format("{}{} ({})", terms.empty() ? "" : ", ", t.key, t.description);
  app.add_option("--link-errors", s.link_errors,
                 "instead of the accuracy runs: the laptop link at these comma-separated bit-error rates (e.g. "
                 "1e-5,1e-4,1e-3), unsigned and signed, over --seeds streams of 300 s x --duration-scale; writes "
                 "link_errors.md")
      ->type_name("RATES");
  app.add_option("--faults", s.faults,
                 "instead of the accuracy runs: the fault campaign, each of these comma-separated kinds (or all: " +
                     join_names(bench::fault_campaign_kinds()) + ") at a random moment of a lab run per seed; writes faults.md")
      ->type_name("KINDS");
  app.add_option("--oracle-fitted", s.oracle_fitted,
                 "experiment: comma-separated calibration terms the oracle of calibrated runs takes from the fitted calibration "
                 "instead of the truth: " + terms);
}

void check_modes(Settings& s) {
  s.modes = split(s.calibrations);
  for (const std::string& m : s.modes)
    if (m != "none" && m != "fit") throw bad_request("unknown --calibration '" + m + "'; choose none and/or fit");
  for (const std::string& term : split(s.oracle_fitted)) {
    if (!bench::known_oracle_fitted_term(term)) {
      std::string known;
      for (const auto& t : bench::oracle_fitted_terms()) known += fmt::format(" {} ({})\n", t.key, t.description);
      throw bad_request("unknown --oracle-fitted term '" + term + "'; known:\n" + known);
    }
  }
  if (!s.oracle_fitted.empty() && !s.want_fit())
    throw bad_request("--oracle-fitted needs calibrated runs (--calibration fit): only they have a fitted calibration");
}

using bench::parallel_for;

// One calibration per unit (preset × variant × seed), fitted from a rig run with its own noise.
struct UnitKey {
  std::string preset;
  std::string variant;
  std::uint64_t seed;
};

struct UnitCalibrations {
  std::vector<UnitKey> keys;
  std::vector<bench::UnitCalibration> results;

  const bench::UnitCalibration& of(const std::string& preset, const std::string& variant, std::uint64_t seed) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i].preset == preset && keys[i].variant == variant && keys[i].seed == seed) return results[i];
    throw std::logic_error("no calibration for " + preset + " " + variant);
  }
};

UnitCalibrations calibrate_units(const Settings& s) {
  UnitCalibrations units;
  if (!s.want_fit()) return units;
  for (const std::string& preset_name : split(s.presets))
    for (const std::string& variant : split(s.variants))
      for (int k = 0; k < s.seeds; ++k) units.keys.push_back({preset_name, variant, s.first_seed + static_cast<std::uint64_t>(k)});
  units.results.resize(units.keys.size());
  std::mutex print_mutex;
  parallel_for(units.keys.size(), s.jobs, [&](std::size_t i) {
    const UnitKey& key = units.keys[i];
    const auto preset = sim::preset_by_name(key.preset);
    if (!preset) return;
    bench::UnitCalibration& c = units.results[i];
    c = bench::calibrate_unit(*preset, key.variant, key.seed, key.seed + kRigSeedOffset);
    const std::lock_guard lock(print_mutex);
    std::fprintf(stderr, "[calibration %zu/%zu] %s %s unit %llu: %.1f s wall%s%s\n", i + 1, units.keys.size(), key.preset.c_str(),
                 key.variant.c_str(), static_cast<unsigned long long>(key.seed), c.wall_s, c.error.empty() ? "" : " ERROR: ",
                 c.error.c_str());
  });
  for (const auto& c : units.results)
    if (!c.error.empty()) throw bad_request(c.error);
  return units;
}

// Every case (scenario × preset × variant × calibration) and its runs.
struct Plan {
  struct Case {
    std::vector<std::size_t> runs;
  };
  std::vector<bench::RunSpec> specs;
  std::vector<Case> cases;
};

sim::Scenario varied_scenario(const std::string& scenario_name, sim::UnitPreset preset, const std::string& variant) {
  auto scenario = sim::make_scenario(scenario_name, preset);
  if (!scenario) throw bad_request("unknown scenario '" + scenario_name + "'");
  if (!bench::apply_variant(variant, scenario->unit)) {
    std::string known;
    for (const auto& v : bench::world_variants()) known += fmt::format(" {} ({})\n", v.key, v.description);
    throw bad_request("unknown variant '" + variant + "'; known:\n" + known);
  }
  return *scenario;
}

Plan plan_runs(const Settings& s, const UnitCalibrations& units) {
  Plan plan;
  for (const std::string& scenario_name : split(s.scenarios)) {
    for (const std::string& preset_name : split(s.presets)) {
      const auto preset = sim::preset_by_name(preset_name);
      if (!preset || *preset == sim::UnitPreset::perfect) throw bad_request("unknown or noiseless preset '" + preset_name + "'");
      for (const std::string& variant : split(s.variants)) {
        for (const std::string& mode : s.modes) {
          Plan::Case c;
          double duration_s = 0.0;
          const sim::Scenario scaled = scaled_scenario(varied_scenario(scenario_name, *preset, variant), s.scale, duration_s);
          for (int k = 0; k < s.seeds; ++k) {
            for (const bool single : {false, true}) {
              // The single-IMU baseline does not depend on the firmware's calibration: run it once.
              if (single && (s.no_single || variant != "none" || mode != s.modes.front())) continue;
              bench::RunSpec spec;
              spec.firmware = s.firmware;
              spec.scenario = scaled;
              spec.preset = preset_name;
              spec.variant = variant;
              spec.seed = s.first_seed + static_cast<std::uint64_t>(k);
              spec.unit_seed = spec.seed;
              spec.calibration_mode = mode;
              if (mode == "fit") spec.calibration = units.of(preset_name, variant, spec.seed).calibration;
              spec.oracle_fitted = split(s.oracle_fitted);
              spec.duration_s = duration_s;
              spec.converged_after_s = s.converged_after_s;
              spec.single_imu = single;
              spec.keep_allan_series = k == 0 && variant == "none" && !s.no_plot;
              c.runs.push_back(plan.specs.size());
              plan.specs.push_back(spec);
            }
          }
          plan.cases.push_back(c);
        }
      }
    }
  }
  return plan;
}

std::vector<bench::RunResult> run_all(const Settings& s, const Plan& plan) {
  std::vector<bench::RunResult> results(plan.specs.size());
  std::mutex print_mutex;
  std::size_t done = 0;
  parallel_for(plan.specs.size(), s.jobs, [&](std::size_t i) {
    const bench::RunSpec& spec = plan.specs[i];
    results[i] = bench::run_case(spec);
    const std::lock_guard lock(print_mutex);
    ++done;
    std::fprintf(stderr, "[%zu/%zu] %s %s %s %s seed %llu%s: %.1f s wall%s%s\n", done, plan.specs.size(), spec.scenario.name.c_str(),
                 spec.preset.c_str(), spec.variant.c_str(), spec.calibration_mode.c_str(), static_cast<unsigned long long>(spec.seed),
                 spec.single_imu ? " (single IMU)" : "", results[i].wall_s, results[i].error.empty() ? "" : " ERROR: ",
                 results[i].error.c_str());
  });
  for (const auto& r : results) {
    if (!r.error.empty()) throw cli::Stop{cli::kBadCommandLine, "error: a run could not start: " + r.error};
    if (r.unscored_samples > 0) {
      cli::report(kProgram, fmt::format("warning: {} {} seed {}: {} samples came before any truth and are not scored",
                                        r.spec.scenario.name, r.spec.preset, r.spec.seed, r.unscored_samples));
    }
  }
  return results;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw cli::Stop{cli::kBadOutput, "error: " + path.string() + ": cannot write"};
}

int write_report(const Settings& s, const UnitCalibrations& units, const Plan& plan, const std::vector<bench::RunResult>& results) {
  bench::ReportHeader header;
  header.command = s.command;
  header.seeds = s.seeds == 1 ? fmt::format("{}", s.first_seed)
                              : fmt::format("{}–{}", s.first_seed, s.first_seed + static_cast<std::uint64_t>(s.seeds) - 1);
  header.duration_scale = s.scale;
  header.oracle_fitted = s.oracle_fitted;
  if (s.want_fit()) header.calibration_section = bench::fit_check_markdown(units.results, kRigSeedOffset);
  std::vector<bench::CaseSummary> summaries;
  for (const Plan::Case& c : plan.cases) {
    std::vector<bench::RunResult> runs;
    for (std::size_t i : c.runs) runs.push_back(results[i]);
    summaries.push_back(bench::summarize(runs));
    header.total_wall_s += summaries.back().wall_s;
    if (s.no_plot) continue;
    std::string error;
    const auto png = bench::write_allan_plot(runs, s.out_dir, error);
    if (png.empty()) {
      std::fprintf(stderr, "driftless-bench: no plot for %s %s: %s\n", summaries.back().scenario.c_str(), summaries.back().preset.c_str(),
                   error.c_str());
    } else {
      std::fprintf(stderr, "driftless-bench: wrote %s\n", png.c_str());
    }
  }
  const std::string markdown = bench::markdown_report(header, summaries);
  write_file(std::filesystem::path(s.out_dir) / "bench.md", markdown);
  write_file(std::filesystem::path(s.out_dir) / "bench.json", bench::json_report(header, summaries));
  std::fputs(markdown.c_str(), stdout);
  return cli::kSuccess;
}

int link_error_benchmark(const Settings& s) {
  bench::LinkErrorSettings settings;
  for (const std::string& text : split(s.link_errors)) {
    double rate = 0.0;
    try {
      std::size_t used = 0;
      rate = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
      throw bad_request("--link-errors: '" + text + "' is not a number");
    }
    if (!(rate > 0.0 && rate < 0.1)) throw bad_request("--link-errors: " + text + " is not a bit-error rate above 0 and below 0.1");
    settings.bit_error_rates.push_back(rate);
  }
  if (settings.bit_error_rates.empty()) throw bad_request("--link-errors: give at least one bit-error rate");
  settings.seeds = s.seeds;
  settings.first_seed = s.first_seed;
  settings.duration_s = 300.0 * s.scale;
  settings.jobs = s.jobs;
  std::error_code ec;
  std::filesystem::create_directories(s.out_dir, ec);
  if (ec) throw cli::Stop{cli::kBadOutput, "error: " + s.out_dir + ": cannot create the output folder: " + ec.message()};
  const std::string markdown = bench::link_errors_markdown(settings, bench::measure_link_errors(settings), s.command);
  write_file(std::filesystem::path(s.out_dir) / "link_errors.md", markdown);
  std::fputs(markdown.c_str(), stdout);
  return cli::kSuccess;
}

int fault_campaign(const Settings& s) {
  bench::FaultCampaignSettings settings;
  const std::vector<std::string> known = bench::fault_campaign_kinds();
  settings.kinds = s.faults == "all" ? known : split(s.faults);
  for (const std::string& kind : settings.kinds)
    if (std::find(known.begin(), known.end(), kind) == known.end())
      throw bad_request("--faults: unknown kind '" + kind + "' (known: " + join_names(known) + ")");
  settings.seeds = s.seeds;
  settings.first_seed = s.first_seed;
  settings.jobs = s.jobs;
  std::error_code ec;
  std::filesystem::create_directories(s.out_dir, ec);
  if (ec) throw cli::Stop{cli::kBadOutput, "error: " + s.out_dir + ": cannot create the output folder: " + ec.message()};
  const std::vector<bench::FaultRun> runs = bench::run_fault_campaign(settings);
  for (const auto& r : runs)
    if (!r.error.empty()) throw cli::Stop{cli::kBadCommandLine, "error: a run could not start: " + r.error};
  const std::string markdown = bench::fault_campaign_markdown(settings, runs, s.command);
  write_file(std::filesystem::path(s.out_dir) / "faults.md", markdown);
  std::fputs(markdown.c_str(), stdout);
  return cli::kSuccess;
}

int benchmark(Settings& s) {
  if (!s.link_errors.empty()) return link_error_benchmark(s);
  if (!s.faults.empty()) return fault_campaign(s);
  check_modes(s);
  s.firmware = cli::unit_config_or_stop(kProgram, s.config_path);
  const UnitCalibrations units = calibrate_units(s);
  const Plan plan = plan_runs(s, units);
  std::error_code ec;
  std::filesystem::create_directories(s.out_dir, ec);
  if (ec) throw cli::Stop{cli::kBadOutput, "error: " + s.out_dir + ": cannot create the output folder: " + ec.message()};
  const std::vector<bench::RunResult> results = run_all(s, plan);
  return write_report(s, units, plan, results);
}

}  // namespace

constexpr const char* kDescription =
    "Accuracy of the DriftLess estimator on the simulated unit against the truth, an oracle and baselines";

int main(int argc, char** argv) {
  const auto benchmark_as_typed = [argc, argv](Settings& s) {
    s.command = "driftless-bench";
    for (int i = 1; i < argc; ++i) s.command += std::string(" ") + argv[i];
    return benchmark(s);
  };
  return cli::run_main<Settings>(kProgram, kDescription, argc, argv, describe_command_line, benchmark_as_typed);
}

// driftless-bench: how much bias is left. Runs the real superloop on the simulated unit over the
// scenarios, presets and seeds asked for, scores the output against the truth, against an oracle
// estimator on the same samples and against the baselines, and writes a markdown report, JSON and
// Allan-deviation plots. A benchmark: it prints figures and never passes or fails on them.
#include <CLI/CLI.hpp>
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

// The calibration-rig run of unit N has run seed N + this: the same unit, other noise.
constexpr std::uint64_t kRigSeedOffset = 1'000'000;

int fail(const std::string& message) {
  std::fprintf(stderr, "driftless-bench: error: %s\n", message.c_str());
  return 2;
}

// The scenario shortened by `scale`; a thermal ramp is compressed with it (so a short run still
// sees the whole 20 → 45 °C), and a run with a fault always lasts 10 min past the fault.
sim::Scenario scaled_scenario(sim::Scenario s, double scale, double& duration_s) {
  duration_s = s.default_duration_s * scale;
  if (auto* ramp = std::get_if<sim::TemperatureRamp>(&s.unit.world.temperature)) ramp->duration_s *= scale;
  for (const sim::Fault& f : s.unit.faults) duration_s = std::max(duration_s, hal::to_seconds(f.at) + 600.0);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Accuracy of the DriftLess estimator on the simulated unit against the truth, an oracle and baselines"};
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
  app.add_option("--scenarios", scenarios, "comma-separated scenarios (lab, thermal, flight, shock, turntable)");
  app.add_option("--presets", presets, "comma-separated sensor presets (datasheet, real_part, ideal)");
  app.add_option("--variants", variants, "comma-separated error-source experiments (none, no_g_sensitivity, ...)");
  app.add_option("--calibration", calibrations,
                 "comma-separated: none (uncalibrated firmware), fit (calibrated from a calibration-rig run of the same unit)");
  app.add_option("--seeds", seeds, "seeds per case")->check(CLI::Range(1, 1000));
  app.add_option("--first-seed", first_seed, "the first seed; the others follow it");
  app.add_option("--duration-scale", scale, "fraction of each scenario's default duration")->check(CLI::Range(0.01, 10.0));
  app.add_option("--converged-after", converged_after_s, "seconds after start from which residuals and NEES count")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--jobs", jobs, "runs in parallel")->check(CLI::Range(1, 64));
  app.add_flag("--no-single", no_single, "skip the single-IMU baseline runs");
  app.add_flag("--no-plot", no_plot, "do not draw the Allan-deviation plots");
  app.add_option("--out", out_dir, "folder for bench.md, bench.json and the plots");
  CLI11_PARSE(app, argc, argv);

  std::string command = "driftless-bench";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];

  const std::vector<std::string> modes = split(calibrations);
  for (const std::string& m : modes)
    if (m != "none" && m != "fit") return fail("unknown --calibration '" + m + "'; choose none and/or fit");
  const bool want_fit = std::find(modes.begin(), modes.end(), "fit") != modes.end();

  // One calibration per unit (preset × seed), fitted from a rig run with its own noise.
  struct UnitKey {
    std::string preset;
    std::string variant;
    std::uint64_t seed;
  };
  std::vector<UnitKey> unit_keys;
  if (want_fit) {
    for (const std::string& preset_name : split(presets))
      for (const std::string& variant : split(variants))
        for (int k = 0; k < seeds; ++k) unit_keys.push_back({preset_name, variant, first_seed + static_cast<std::uint64_t>(k)});
  }
  std::vector<bench::UnitCalibration> unit_calibrations(unit_keys.size());
  const auto find_calibration = [&](const std::string& preset_name, const std::string& variant,
                                    std::uint64_t seed) -> const bench::UnitCalibration& {
    for (std::size_t i = 0; i < unit_keys.size(); ++i)
      if (unit_keys[i].preset == preset_name && unit_keys[i].variant == variant && unit_keys[i].seed == seed)
        return unit_calibrations[i];
    throw std::logic_error("no calibration for " + preset_name + " " + variant);
  };
  {
    std::atomic<std::size_t> next{0};
    std::mutex print_mutex;
    const auto worker = [&] {
      for (std::size_t i = next++; i < unit_keys.size(); i = next++) {
        const auto preset = sim::preset_by_name(unit_keys[i].preset);
        if (!preset) continue;
        unit_calibrations[i] =
            bench::calibrate_unit(*preset, unit_keys[i].variant, unit_keys[i].seed, unit_keys[i].seed + kRigSeedOffset);
        const std::lock_guard lock(print_mutex);
        std::fprintf(stderr, "[calibration %zu/%zu] %s %s unit %llu: %.1f s wall%s%s\n", i + 1, unit_keys.size(),
                     unit_keys[i].preset.c_str(), unit_keys[i].variant.c_str(),
                     static_cast<unsigned long long>(unit_keys[i].seed), unit_calibrations[i].wall_s,
                     unit_calibrations[i].error.empty() ? "" : " ERROR: ", unit_calibrations[i].error.c_str());
      }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    for (const auto& c : unit_calibrations)
      if (!c.error.empty()) return fail(c.error);
  }

  // Every case (scenario × preset × variant × calibration) and its runs.
  struct Case {
    std::vector<std::size_t> runs;
  };
  std::vector<bench::RunSpec> specs;
  std::vector<Case> cases;
  for (const std::string& scenario_name : split(scenarios)) {
    for (const std::string& preset_name : split(presets)) {
      const auto preset = sim::preset_by_name(preset_name);
      if (!preset || *preset == sim::UnitPreset::perfect) return fail("unknown or noiseless preset '" + preset_name + "'");
      for (const std::string& variant : split(variants)) {
        for (const std::string& mode : modes) {
          auto scenario = sim::make_scenario(scenario_name, *preset);
          if (!scenario) return fail("unknown scenario '" + scenario_name + "'");
          if (!bench::apply_variant(variant, scenario->unit.world)) {
            std::string known;
            for (const auto& v : bench::world_variants()) known += fmt::format(" {} ({})\n", v.key, v.description);
            return fail("unknown variant '" + variant + "'; known:\n" + known);
          }
          Case c;
          double duration_s = 0.0;
          const sim::Scenario scaled = scaled_scenario(*scenario, scale, duration_s);
          for (int k = 0; k < seeds; ++k) {
            for (const bool single : {false, true}) {
              // The single-IMU baseline does not depend on the firmware's calibration: run it once.
              if (single && (no_single || variant != "none" || mode != modes.front())) continue;
              bench::RunSpec spec;
              spec.scenario = scaled;
              spec.preset = preset_name;
              spec.variant = variant;
              spec.seed = first_seed + static_cast<std::uint64_t>(k);
              spec.unit_seed = spec.seed;
              spec.calibration_mode = mode;
              if (mode == "fit") spec.calibration = find_calibration(preset_name, variant, spec.seed).calibration;
              spec.duration_s = duration_s;
              spec.converged_after_s = converged_after_s;
              spec.single_imu = single;
              spec.keep_allan_series = k == 0 && variant == "none" && !no_plot;
              c.runs.push_back(specs.size());
              specs.push_back(spec);
            }
          }
          cases.push_back(c);
        }
      }
    }
  }

  std::filesystem::create_directories(out_dir);
  std::vector<bench::RunResult> results(specs.size());
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  std::size_t done = 0;
  const auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      results[i] = bench::run_case(specs[i]);
      const std::lock_guard lock(print_mutex);
      ++done;
      std::fprintf(stderr, "[%zu/%zu] %s %s %s %s seed %llu%s: %.1f s wall%s%s\n", done, specs.size(), specs[i].scenario.name.c_str(),
                   specs[i].preset.c_str(), specs[i].variant.c_str(), specs[i].calibration_mode.c_str(),
                   static_cast<unsigned long long>(specs[i].seed),
                   specs[i].single_imu ? " (single IMU)" : "", results[i].wall_s, results[i].error.empty() ? "" : " ERROR: ",
                   results[i].error.c_str());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (const auto& r : results) {
    if (!r.error.empty()) return fail("a run could not start: " + r.error);
  }

  bench::ReportHeader header;
  header.command = command;
  header.seeds = seeds == 1 ? fmt::format("{}", first_seed) : fmt::format("{}–{}", first_seed, first_seed + static_cast<std::uint64_t>(seeds) - 1);
  header.duration_scale = scale;
  if (want_fit) header.calibration_section = bench::fit_check_markdown(unit_calibrations, kRigSeedOffset);
  std::vector<bench::CaseSummary> summaries;
  for (const Case& c : cases) {
    std::vector<bench::RunResult> runs;
    for (std::size_t i : c.runs) runs.push_back(results[i]);
    summaries.push_back(bench::summarize(runs));
    header.total_wall_s += summaries.back().wall_s;
    if (!no_plot) {
      std::string error;
      const auto png = bench::write_allan_plot(runs, out_dir, error);
      if (png.empty()) {
        std::fprintf(stderr, "driftless-bench: no plot for %s %s: %s\n", summaries.back().scenario.c_str(), summaries.back().preset.c_str(),
                     error.c_str());
      } else {
        std::fprintf(stderr, "driftless-bench: wrote %s\n", png.c_str());
      }
    }
  }
  const std::string markdown = bench::markdown_report(header, summaries);
  std::ofstream(std::filesystem::path(out_dir) / "bench.md") << markdown;
  std::ofstream(std::filesystem::path(out_dir) / "bench.json") << bench::json_report(header, summaries);
  std::fputs(markdown.c_str(), stdout);
  return 0;
}

#include "fault_campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <random>
#include <thread>

#include "driftless/firmware/superloop.hpp"
#include "driftless/sim_board/filter_bias_truth.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "calibration_runs.hpp"
#include "parallel_for.hpp"

namespace driftless::bench {
namespace {

constexpr double kRunAfterFaultS = 600.0;
constexpr double kCleanForS = 10.0;
constexpr std::uint16_t kAbnormalFlags = est::output_flags::degraded | est::output_flags::timing_anomaly |
                                         est::output_flags::filter_recovered | est::output_flags::servo_fault |
                                         est::output_flags::bias_step;

// The campaign's kinds: the simulator's (sim::kAllFaultKinds) but bus_hang, which blocks real time
// and ends the program by design (docs/reliability.md, Watchdog), and the sensor kinds on both
// sensors at once ("_both").
constexpr std::string_view kBothSuffix = "_both";
constexpr std::string_view kClockBack = "clock_jump_back";  // the clock set a second back
constexpr std::array<sim::FaultKind, 2> kOnBoth{sim::FaultKind::sensor_reset, sim::FaultKind::stuck_data};

std::vector<std::string> campaign_kinds() {
  std::vector<std::string> names;
  for (const sim::FaultKind kind : sim::kAllFaultKinds) {
    if (kind != sim::FaultKind::bus_hang) names.emplace_back(sim::to_string(kind));
  }
  for (const sim::FaultKind kind : kOnBoth) names.push_back(std::string(sim::to_string(kind)) + std::string(kBothSuffix));
  names.emplace_back(kClockBack);
  return names;
}

// The fault as a user would inject it (sim::typical_fault, as driftless --fault does), with
// longer freezes and stalls so that they outlast the detectors' windows.
std::optional<sim::Fault> make_fault(const std::string& name, double at_s, int target) {
  std::string_view kind_name = name;
  const bool back = kind_name == kClockBack;
  if (back) kind_name = "clock_jump";
  if (kind_name.ends_with(kBothSuffix)) {
    kind_name.remove_suffix(kBothSuffix.size());
    target = sim::kBothTargets;
  }
  const std::optional<sim::FaultKind> kind = sim::fault_kind_by_name(kind_name);
  if (!kind || *kind == sim::FaultKind::bus_hang) return std::nullopt;
  sim::Fault f = sim::typical_fault(*kind, hal::from_seconds(at_s), sim::bus_wide(*kind) ? 0 : target);
  if (*kind == sim::FaultKind::stuck_data) f.duration = hal::from_seconds(0.5);
  if (*kind == sim::FaultKind::servo_stall) f.duration = hal::from_seconds(30.0);
  if (back) f.step_s = -1.0;
  return f;
}

// Everything DRIFTLESS_STATUS counts that a fault can raise.
std::uint64_t health_counts(const fw::Superloop& loop) {
  const fw::LoopCounters& l = loop.counters();
  std::uint64_t sum = l.pairing_losses + l.repeated_samples_withheld + l.sensor_restarts + l.data_ready_timeouts +
                      l.data_ready_spurious + l.servo_errors + l.pwm_restarts + l.clock_steps + loop.health().pwm_i2c_errors;
  for (int i = 0; i < 2; ++i) {
    const drv::Mpu6050Counters& c = loop.imu(i).counters();
    sum += c.bus_nacks + c.bus_errors + c.fifo_overflows + c.stuck_data + c.resets + c.fifo_flushes;
    sum += loop.estimator().servo_watch().uncommanded_motions(i) + loop.estimator().servo_watch().misplacements(i);
  }
  return sum;
}

class FaultWatch final : public fw::SampleObserver {
 public:
  FaultWatch(FaultRun& run, const fw::Superloop& loop, const simboard::FilterBiasTruth& truth)
      : run_(run), loop_(loop), truth_(truth) {}
  void set_boot_time(hal::TimeNs boot) { boot_s_ = hal::to_seconds(boot); }

  // The estimates against the truth each time both servos rest at an end (the truth cannot say
  // what a filter should hold while a horn moves); the last such comparison is the run's.
  void set_truth(const sim::TruthSample& t) {
    // The counters as they stood before the fault, on the simulator's clock: a sample stamped
    // before the fault can be processed after it, with the fault's counts already in.
    if (t.t_s < run_.fault_at_s + boot_s_) counts_before_ = health_counts(loop_);
    // With both sensors out no sample reaches on_sample: HEARTBEAT's critical state is the flag.
    if (t.t_s >= run_.fault_at_s + boot_s_ && loop_.health().critical) {
      if (!run_.detected_after_s) run_.detected_after_s = t.t_s - boot_s_ - run_.fault_at_s;
      run_.output_flagged = true;
    }
    const std::optional<simboard::FilterBias> truth = truth_.at(t);
    if (!truth) return;
    const auto& g = loop_.estimator().gyro_filter();
    const auto& a = loop_.estimator().accel_filter();
    double worst = 0.0;
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      worst = std::max(worst, ((g.bias(i) - truth->gyro[k]).array().abs() / g.sigma(i).array()).maxCoeff());
      worst = std::max(worst, ((a.bias(i) - truth->accel[k]).array().abs() / a.sigma(i).array()).maxCoeff());
    }
    run_.worst_bias_sigmas = worst;
  }

  void on_sample(const fw::StreamSample& sample, const fw::UnitEstimatorOutput& out) override {
    const double t = static_cast<double>(sample.time_usec) / 1e6;
    const std::uint64_t counts = health_counts(loop_);
    const bool abnormal = (out.flags & kAbnormalFlags) != 0;
    if (t < run_.fault_at_s) {
      last_t_ = t;
      return;
    }
    if (last_t_) run_.longest_gap_s = std::max(run_.longest_gap_s, t - *last_t_);
    last_t_ = t;
    const bool counted = counts != counts_before_;
    if (!run_.detected_after_s && (abnormal || counted)) run_.detected_after_s = t - run_.fault_at_s;
    run_.output_flagged = run_.output_flagged || abnormal;
    run_.counted = run_.counted || counted;
    if (abnormal) {
      clean_since_.reset();
    } else if (!clean_since_) {
      clean_since_ = t;
    }
    if (!run_.clean_after_s && clean_since_ && run_.detected_after_s && t - *clean_since_ >= kCleanForS)
      run_.clean_after_s = *clean_since_ - run_.fault_at_s;
  }


 private:
  FaultRun& run_;
  const fw::Superloop& loop_;
  const simboard::FilterBiasTruth& truth_;
  std::uint64_t counts_before_ = 0;
  std::optional<double> last_t_;
  std::optional<double> clean_since_;
  double boot_s_ = 0.0;  // the simulator's clock at the stream's time 0
};

FaultRun run_one(const std::string& kind, std::uint64_t seed, const est::Calibration& calibration) {
  FaultRun run;
  run.kind = kind;
  run.seed = seed;
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + std::hash<std::string>{}(kind));
  run.fault_at_s = std::uniform_real_distribution<double>(240.0, 480.0)(rng);
  run.target = static_cast<int>(rng() % 2);
  auto scenario = sim::make_scenario("lab", sim::UnitPreset::datasheet);
  if (kind != "none") {
    const auto fault = make_fault(kind, run.fault_at_s, run.target);
    if (!fault) {
      run.error = "unknown fault kind " + kind;
      return run;
    }
    scenario->unit.faults.push_back(*fault);
    run.target = sim::bus_wide(fault->kind) ? 0 : fault->target;
  }
  scenario->unit.unit_seed = seed;
  fw::UnitConfig config;
  est::apply_calibration(calibration, config.estimator);
  simboard::SimBoard sim(scenario->unit, config, seed);
  const simboard::FilterBiasTruth truth(config.estimator, sim.unit().calibration_truth());
  fw::Superloop loop(sim.board(), config);
  FaultWatch watch(run, loop, truth);
  sim.add_truth_sink([&watch](const sim::TruthSample& t) { watch.set_truth(t); });
  loop.set_observer(&watch);
  if (!loop.start(run.error)) return run;
  // The fault script runs on the simulator's clock; the stream's time starts at the loop's boot.
  run.fault_at_s -= hal::to_seconds(loop.boot_time());
  watch.set_boot_time(loop.boot_time());
  sim.run_until(loop, hal::from_seconds(run.fault_at_s + kRunAfterFaultS) + loop.boot_time());
  return run;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string seconds(double s) { return std::isnan(s) ? "–" : fmt::format("{:.2f}", s); }

}  // namespace

std::vector<std::string> fault_campaign_kinds() {
  std::vector<std::string> names{"none"};
  for (std::string& k : campaign_kinds()) names.push_back(std::move(k));
  return names;
}

std::vector<FaultRun> run_fault_campaign(const FaultCampaignSettings& s) {
  // Each unit calibrated first, from a rig run with its own noise, as a user's unit is.
  std::vector<UnitCalibration> calibrations(static_cast<std::size_t>(s.seeds));
  parallel_for(calibrations.size(), s.jobs, [&](std::size_t k) {
    const std::uint64_t seed = s.first_seed + k;
    calibrations[k] = calibrate_unit(sim::UnitPreset::datasheet, "none", seed, seed + 1'000'000);
  });
  std::vector<std::pair<std::string, std::uint64_t>> plan;
  for (const std::string& kind : s.kinds)
    for (int k = 0; k < s.seeds; ++k) plan.emplace_back(kind, s.first_seed + static_cast<std::uint64_t>(k));
  std::vector<FaultRun> runs(plan.size());
  std::mutex print;
  parallel_for(plan.size(), s.jobs, [&](std::size_t i) {
    const UnitCalibration& c = calibrations[plan[i].second - s.first_seed];
    if (c.error.empty()) {
      runs[i] = run_one(plan[i].first, plan[i].second, c.calibration);
    } else {
      runs[i].kind = plan[i].first;
      runs[i].error = c.error;
    }
    const std::lock_guard lock(print);
    std::fprintf(stderr, "[fault %zu/%zu] %s seed %llu%s%s\n", i + 1, plan.size(), plan[i].first.c_str(),
                 static_cast<unsigned long long>(plan[i].second), runs[i].error.empty() ? "" : " ERROR: ",
                 runs[i].error.c_str());
  });
  return runs;
}

std::string fault_campaign_markdown(const FaultCampaignSettings& s, const std::vector<FaultRun>& runs,
                                    const std::string& command) {
  std::string md = "# Fault campaign\n\n`" + command + "`\n\n";
  md += fmt::format(
      "Lab scenario, datasheet sensors, each unit calibrated from a rig run of its own (firmware defaults otherwise), "
      "{} seeds per kind; each fault at a random "
      "moment 240–480 s into the run, on sensor or servo 1 or 2 at random; the run goes on 600 s after it. "
      "Detected: the first output flag (degraded, servo fault, timing anomaly, filter recovered, bias step), HEARTBEAT critical, or "
      "DRIFTLESS_STATUS health counter (I2C errors of the sensors or the PCA9685, resets, FIFO overflows or flushes, "
      "freezes, pairing losses, servo watch, servo commands not taken, PCA9685 set up again, data-ready timeouts or "
      "spurious edges, clock steps) after the fault. On: the runs whose fault hit sensor or servo 1 / 2 / both (bus-wide kinds count "
      "as 1). Clean: the output without those flags for 10 s, counted from when it became clean. Gap: the longest "
      "time between two output samples from the fault on. Bias: the largest |estimate − truth| / σ over all 24 bias "
      "states at the end.\n\n",
      s.seeds);
  md += "| fault | runs | on 1 / 2 / both | detected | detected after (median / max) s | output flagged | clean after "
        "(median / max) s | longest gap s | bias ≤ 3σ at the end | worst bias σ |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& kind : s.kinds) {
    std::vector<double> detect, clean, gaps, sigmas;
    int total = 0, detected = 0, flagged = 0, within = 0;
    std::array<int, 3> on{};
    for (const FaultRun& r : runs) {
      if (r.kind != kind || !r.error.empty()) continue;
      ++total;
      ++on[static_cast<std::size_t>(std::clamp(r.target, 0, 2))];
      if (r.detected_after_s) {
        ++detected;
        detect.push_back(*r.detected_after_s);
      }
      if (r.output_flagged) ++flagged;
      if (r.clean_after_s) clean.push_back(*r.clean_after_s);
      gaps.push_back(r.longest_gap_s);
      sigmas.push_back(r.worst_bias_sigmas);
      if (r.worst_bias_sigmas <= 3.0) ++within;
    }
    const auto max_of = [](const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); };
    const std::string on_text = kind == "none" ? "–" : fmt::format("{} / {} / {}", on[0], on[1], on[2]);
    md += fmt::format("| {} | {} | {} | {} | {} / {} | {} | {} / {} | {} | {} | {:.1f} |\n", kind, total, on_text, detected,
                      seconds(median(detect)), seconds(max_of(detect)), flagged, seconds(median(clean)),
                      seconds(max_of(clean)), seconds(max_of(gaps)), within, max_of(sigmas));
  }
  return md;
}

}  // namespace driftless::bench

#include "run_summary.hpp"

#include <fmt/format.h>

#include <numbers>

namespace driftless::app {
namespace {

constexpr double kDphPerRadps = 180.0 / std::numbers::pi * 3600.0;
constexpr double kMgPerMps2 = 1000.0 / 9.80665;

void bias_rows(std::string& out, const char* quantity, const est::BiasFilter<fw::EstimatorScalar>& filter,
               const std::optional<simboard::FilterBias>& truth, bool gyro) {
  const double scale = gyro ? kDphPerRadps : kMgPerMps2;
  const char* unit = gyro ? "°/h" : "mg";
  for (int s = 0; s < 2; ++s) {
    for (int a = 0; a < 3; ++a) {
      const double estimate = static_cast<double>(filter.bias(s)(a)) * scale;
      const double sigma = static_cast<double>(filter.sigma(s)(a)) * scale;
      if (truth) {
        const auto& t = gyro ? truth->gyro[static_cast<std::size_t>(s)] : truth->accel[static_cast<std::size_t>(s)];
        const double true_value = t(a) * scale;
        out += fmt::format("    {} {} {}  {:>11.2f} {:<4} {:>11.2f} {:>8.2f} {:>9.2f}\n", quantity, s + 1, "xyz"[a], true_value, unit,
                           estimate, sigma, estimate - true_value);
      } else {
        out += fmt::format("    {} {} {}  {:>11.2f} {:<4} ± {:.2f}\n", quantity, s + 1, "xyz"[a], estimate, unit, sigma);
      }
    }
  }
}

}  // namespace

void OutputAverager::on_sample(const fw::StreamSample& sample, const fw::UnitEstimatorOutput& out) {
  if (sample.input.t_s < from_s_) return;
  gyro_ += out.gyro_radps.cast<double>();
  accel_ += out.accel_mps2.cast<double>();
  count_ += 1.0;
}

std::string format_summary(const RunFacts& facts, const fw::Superloop& loop, const OutputAverager& averager,
                           const TruthWindow* truth_window) {
  const auto& c = loop.counters();
  std::string out;
  out += fmt::format("driftless: {}: {:.1f} s of unit time in {:.1f} s wall", facts.title, facts.unit_seconds, facts.wall_seconds);
  if (facts.wall_seconds > 0.0) out += fmt::format(" ({:.0f}x real time)", facts.unit_seconds / facts.wall_seconds);
  out += "\n";
  if (!facts.calibration.empty()) out += "  " + facts.calibration + "\n";
  std::uint32_t overflows = 0, i2c = 0, resets = 0, freezes = 0;
  for (int s = 0; s < 2; ++s) {
    const auto& k = loop.imu(s).counters();
    overflows += k.fifo_overflows;
    i2c += k.bus_nacks + k.bus_errors;
    resets += k.resets > 0 ? k.resets - 1 : 0;
    freezes += k.stuck_data;
  }
  out += fmt::format("  samples: {} dual samples; {} unpaired and {} queue-overflow drops; {} FIFO overflows, {} I2C errors, "
                     "{} sensor re-initialisations, {} data freezes ({} repeated samples withheld), pairing lost {} times, "
                     "clock stepped {} times\n",
                     c.pairs, loop.pairer().unpaired_drops(), loop.pairer().overflow_drops(), overflows, i2c, resets, freezes,
                     c.repeated_samples_withheld, c.pairing_losses, c.clock_steps);
  out += fmt::format("  frames: {} encoded, {} recorded, {} dropped by a full link, {} link stalls; {} loop overruns, "
                     "{} data-ready timeouts, {} spurious data-ready edges, {} servo command errors, PCA9685 set up again "
                     "{} times\n",
                     loop.publisher().frames_encoded(), facts.frames_recorded, loop.tx().frames_dropped(), facts.link_stalls,
                     c.overruns, c.data_ready_timeouts, c.data_ready_spurious, c.servo_errors, c.pwm_restarts);
  out += fmt::format("  sample instants: from each sensor's data-ready edge, but {} and {} samples (sensor 1, 2) timed by "
                     "the read alone; sensor 2's line: {} edges off the sample grid ignored; sensors differenced at one "
                     "instant: {}\n",
                     c.samples_timed_by_read[0], c.samples_timed_by_read[1], loop.data_ready_edges(1).off_grid(),
                     loop.estimator().config().align_sample_instants ? "yes" : "no");
  const auto& g = loop.estimator().gyro_filter();
  const auto& a = loop.estimator().accel_filter();
  out += fmt::format("  filter: gyro {} updates ({} gated, {} recoveries), accel {} updates ({} gated, {} recoveries); "
                     "commands {} applied, {} refused, {} unauthenticated ({})\n",
                     g.accepted_updates(), g.rejected_updates(), g.recoveries(), a.accepted_updates(), a.rejected_updates(),
                     a.recoveries(), loop.commands().counters().applied, loop.commands().counters().refused,
                     loop.commands().unauthenticated_total(),
                     loop.commands().checks_signatures()
                         ? (loop.commands().accepts_unsigned() ? "signed stream; unsigned commands obeyed too"
                                                               : "signed stream, signed commands only")
                         : (loop.commands().accepts_unsigned() ? "no signing key: anyone's commands obeyed"
                                                               : "no signing key: every command refused"));
  if (a.has_landing_angles()) {
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    out += fmt::format("  servo landings (beyond the calibrated end points, the current move): servo 1 {:+.3f}° ± {:.3f}°, "
                       "servo 2 {:+.3f}° ± {:.3f}°\n",
                       a.landing_angle(0) * kDegPerRad, a.landing_sigma(0) * kDegPerRad, a.landing_angle(1) * kDegPerRad,
                       a.landing_sigma(1) * kDegPerRad);
  }
  const auto& watch = loop.estimator().servo_watch();
  out += fmt::format("  servo watch: servo 1 turned uncommanded {} times, rested misplaced {} times; servo 2 {} and {}\n",
                     watch.uncommanded_motions(0), watch.misplacements(0), watch.uncommanded_motions(1), watch.misplacements(1));
  const std::optional<simboard::FilterBias> truth =
      truth_window != nullptr ? truth_window->latest_filter_bias() : std::optional<simboard::FilterBias>{};
  if (truth) {
    // The truth each filter holds, not the raw sensor bias: calibrated, a filter estimates the bias
    // after the calibration's correction with the g-sensitivity compensated (simboard::FilterBiasTruth).
    out += "  bias at the end, each sensor's own frame (truth = what each filter should hold: the true bias after "
           "the calibration's correction, g-sensitivity compensated):\n";
    out += "                      truth           estimate       ±1σ     error\n";
  } else {
    out += "  bias estimates at the end, each sensor's own frame:\n";
  }
  bias_rows(out, "gyro ", g, truth, true);
  bias_rows(out, "accel", a, truth, false);
  if (truth_window != nullptr && averager.count() > 0) {
    const Eigen::Vector3d gyro_residual = (averager.mean_gyro() - truth_window->mean_rate()) * kDphPerRadps;
    const Eigen::Vector3d accel_residual = (averager.mean_accel() - truth_window->mean_force()) * kMgPerMps2;
    out += fmt::format("  corrected output minus truth, mean over the second half: gyro {:+.2f} {:+.2f} {:+.2f} °/h, "
                       "accel {:+.3f} {:+.3f} {:+.3f} mg\n",
                       gyro_residual.x(), gyro_residual.y(), gyro_residual.z(), accel_residual.x(), accel_residual.y(),
                       accel_residual.z());
  }
  return out;
}

}  // namespace driftless::app

#include "bench_run.hpp"

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "driftless/estimator/geometry.hpp"
#include "driftless/firmware/superloop.hpp"
#include "driftless/sim_board/filter_bias_truth.hpp"
#include "driftless/sim_board/sim_board.hpp"
#include "driftless/sim_hal/calibration_truth.hpp"
#include "calibration_runs.hpp"
#include "oracle_config.hpp"
#include "oracle_fitted.hpp"
#include "truth_history.hpp"

namespace driftless::bench {
namespace {

constexpr int kNeesDecimation = 10;

Eigen::Vector3d rotate(const est::Geometry& g, int sensor, double angle, const Eigen::Vector3d& v) {
  return est::sensor_to_body<double>(g, sensor, angle) * v;
}

// What an output's window mean is scored against: the true body rate and specific force without
// the airframe vibration. The vibration is zero-mean with a bounded integral, so the window mean of
// the continuous input has none of it; its samples at the sample instants do, because a component
// near a multiple of the sample rate aliases to near 0 Hz (docs/results.md, flight).
Eigen::Vector3d scored_rate(const sim::TruthSample& t) { return t.omega_b_radps - t.vibration_rate_b_radps; }
Eigen::Vector3d scored_force(const sim::TruthSample& t) { return t.specific_force_b_mps2 - t.vibration_force_b_mps2; }
// The same at sensor k, in S_k (the turn-on calibration's reference).
using simboard::scored_force;
using simboard::scored_rate;

// A dual-IMU sample waiting for the oracle: it needs the angle each servo really settled at,
// which the truth shows only settle_s after the command changed.
struct OracleItem {
  est::DualImuSample input;
  std::optional<est::DualImuSample> true_motion_input;  // for the true-motion oracle, when both chip samples were found
  std::array<std::size_t, 2> event{};
  sim::TruthSample truth;
};

using simboard::true_calibration;

est::EstimatorConfig with_calibration(est::EstimatorConfig config, const est::Calibration& calibration) {
  est::apply_calibration(calibration, config);
  return config;
}

est::EstimatorConfig oracle_estimator_config(const RunSpec& spec, const fw::UnitConfig& config, const sim::UnitCalibrationTruth& unit) {
  est::EstimatorConfig oracle = with_calibration(oracle_config(config.estimator, spec.scenario.unit.world), true_calibration(unit));
  if (spec.calibration) take_fitted_terms(spec.oracle_fitted, *spec.calibration, oracle);
  if (oracle_estimates_landings(spec.oracle_fitted)) {
    const auto& servos = spec.scenario.unit.world.servos;
    take_landing_estimates({servos[0].repeatability_rad, servos[1].repeatability_rad}, oracle);
  }
  return oracle;
}

struct CommandEvent {
  double theta = 0.0;
  bool captured = false;
  double capture_at_abs_s = 0.0;
};

class Scorer final : public fw::SampleObserver {
 public:
  Scorer(const RunSpec& spec, const fw::UnitConfig& config, const sim::UnitCalibrationTruth& unit, RunResult& result)
      : spec_(spec),
        config_(config),
        unit_(unit),
        result_(result),
        oracle_config_(oracle_estimator_config(spec, config, unit)),
        oracle_(oracle_config_),
        true_motion_oracle_(oracle_config_),
        estimate_landings_(oracle_estimates_landings(spec.oracle_fitted)),
        baseline_geometry_(config.estimator.geometry),
        filter_bias_truth_(config.estimator, unit) {
    baseline_geometry_.endpoints = {};  // the baselines are what a user without this calibration does
  }

  void attach(const fw::Superloop& loop) { loop_ = &loop; }
  void on_chip_sample(const sim::ChipSampleTruth& c) {
    std::deque<sim::ChipSampleTruth>& list = chip_samples_[static_cast<std::size_t>(c.sensor)];
    list.push_back(c);
    if (list.size() > kChipSamplesKept) list.pop_front();
  }
  void on_truth(const sim::TruthSample& t) {
    truths_.add(t);
    for (std::size_t k = 0; k < 2; ++k) {
      std::vector<CommandEvent>& list = events_[k];
      if (!list.empty() && !list.back().captured && t.t_s >= list.back().capture_at_abs_s) {
        list.back().theta = oracle_angle(t, k);
        list.back().captured = true;
      }
    }
  }

  void on_sample(const fw::StreamSample& s, const fw::UnitEstimatorOutput& out) override {
    const double boot_s = hal::to_seconds(loop_->boot_time());
    const sim::TruthSample* truth = nearest_truth(boot_s + s.input.t_s);
    if (truth == nullptr) {  // no truth yet to score against
      ++result_.unscored_samples;
      return;
    }
    const sim::TruthSample& tr = *truth;
    const double t = s.input.t_s;
    if (spec_.single_imu) {
      score_single(s, out, tr);
      return;
    }
    score(Method::ours, t, out.gyro_radps, out.accel_mps2, scored_rate(tr), scored_force(tr));
    count_step_alarm(t, (out.flags & est::output_flags::bias_step) != 0);
    if (out.settled[0] && out.settled[1]) {
      const simboard::FilterBias b = filter_bias_truth_.at(tr, {s.input.command_rad[0], s.input.command_rad[1]});
      score_bias(0, t, loop_->estimator(), b.gyro.data(), b.accel.data());
    }
    score_baselines(s, out, tr);
    queue_oracle(s, tr, boot_s);
    drain_oracle(false);
  }

  void finish() {
    if (!spec_.single_imu) drain_oracle(true);
  }

 private:
  const sim::TruthSample* nearest_truth(double abs_t) {
    const sim::TruthSample* t = truths_.nearest(abs_t);
    if (t != nullptr) result_.max_truth_offset_s = std::max(result_.max_truth_offset_s, std::abs(t->t_s - abs_t));
    return t;
  }

  void count_step_alarm(double t, bool on) {
    if (on && !step_flag_on_) {
      if (result_.fault_at_s && t >= *result_.fault_at_s) {
        ++result_.step_alarms_after_fault;
        if (!result_.step_alarm_delay_s) result_.step_alarm_delay_s = t - *result_.fault_at_s;
      } else {
        ++result_.step_alarms_before_fault;
      }
    }
    step_flag_on_ = on;
  }

  void score(Method m, double t, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& omega,
             const Eigen::Vector3d& force) {
    MethodTrace& trace = result_.methods[static_cast<std::size_t>(m)];
    trace.present = true;
    trace.gyro.add(t, gyro - omega);
    trace.accel.add(t, accel - force);
    if (spec_.keep_allan_series) {
      trace.gyro_fine.add(t, gyro - omega);
      trace.accel_fine.add(t, accel - force);
    }
  }

  void score_bias(std::size_t which, double t, const est::Estimator<double>& e, const Eigen::Vector3d* gyro_bias,
                  const Eigen::Vector3d* accel_bias) {
    BiasTrace& trace = result_.bias[which];
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      trace.gyro[k].add(t, e.gyro_filter().bias(i) - gyro_bias[k]);
      trace.accel[k].add(t, e.accel_filter().bias(i) - accel_bias[k]);
    }
    if (t < spec_.converged_after_s || ++nees_tick_[which] % kNeesDecimation != 0) return;
    const auto nees = [&](const est::BiasFilter<double>& f, const Eigen::Vector3d* truth) {
      est::Vec6 err;
      err << f.bias(0) - truth[0], f.bias(1) - truth[1];
      return err.dot(f.covariance().ldlt().solve(err));
    };
    trace.nees_sum[0] += nees(e.gyro_filter(), gyro_bias);
    trace.nees_sum[1] += nees(e.accel_filter(), accel_bias);
    trace.nees_count += 1.0;
  }

  // No compensation and the turn-on calibration, from the same samples and the same choice of
  // sensors (a sensor in transit sees the servo rate, whatever the method).
  void score_baselines(const fw::StreamSample& s, const est::EstimatorOutput& out, const sim::TruthSample& tr) {
    const est::Geometry& g = baseline_geometry_;
    std::array<bool, 2> used{(out.flags & est::output_flags::sensor1_used) != 0, (out.flags & est::output_flags::sensor2_used) != 0};
    if (!used[0] && !used[1]) used = {true, true};
    Eigen::Vector3d raw_g = Eigen::Vector3d::Zero(), raw_a = Eigen::Vector3d::Zero();
    Eigen::Vector3d cal_g = Eigen::Vector3d::Zero(), cal_a = Eigen::Vector3d::Zero();
    double n = 0.0;
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      calibrate(k, s.input.t_s, out.settled[k], s.input.gyro_radps[k], s.input.accel_mps2[k], tr);
      if (!used[k]) continue;
      const double angle = s.input.command_rad[k];
      raw_g += rotate(g, i, angle, s.input.gyro_radps[k]);
      raw_a += rotate(g, i, angle, s.input.accel_mps2[k]);
      cal_g += rotate(g, i, angle, s.input.gyro_radps[k] - calibration_[k].gyro);
      cal_a += rotate(g, i, angle, s.input.accel_mps2[k] - calibration_[k].accel);
      n += 1.0;
    }
    score(Method::raw, s.input.t_s, raw_g / n, raw_a / n, scored_rate(tr), scored_force(tr));
    score(Method::turn_on, s.input.t_s, cal_g / n, cal_a / n, scored_rate(tr), scored_force(tr));
  }

  void score_single(const fw::StreamSample& s, const est::EstimatorOutput& out, const sim::TruthSample& tr) {
    calibrate(0, s.input.t_s, out.settled[0], s.input.gyro_radps[0], s.input.accel_mps2[0], tr);
    const est::Geometry& g = baseline_geometry_;
    const double angle = s.input.command_rad[0];
    score(Method::single_imu, s.input.t_s, rotate(g, 0, angle, s.input.gyro_radps[0] - calibration_[0].gyro),
          rotate(g, 0, angle, s.input.accel_mps2[0] - calibration_[0].accel), scored_rate(tr), scored_force(tr));
  }

  // The most favourable turn-on calibration: the first 60 s after the sensor settles, against the
  // true input at the sensor (as on a perfect reference table), then frozen.
  void calibrate(std::size_t k, double t, bool settled, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel,
                 const sim::TruthSample& tr) {
    Calibration& c = calibration_[k];
    if (c.done || !settled) return;
    if (c.count == 0.0) c.start_s = t;
    if (t - c.start_s >= kCalibrationS) {
      c.gyro = c.gyro_sum / c.count;
      c.accel = c.accel_sum / c.count;
      c.done = true;
      return;
    }
    c.gyro_sum += gyro - scored_rate(tr, k);
    c.accel_sum += accel - scored_force(tr, k);
    c.count += 1.0;
  }

  void queue_oracle(const fw::StreamSample& s, const sim::TruthSample& tr, double boot_s) {
    OracleItem item;
    item.input = s.input;
    for (std::size_t k = 0; k < 2; ++k) {
      if (events_[k].empty() || s.input.command_rad[k] != last_command_[k]) {
        if (!events_[k].empty() && !events_[k].back().captured) {
          events_[k].back().theta = oracle_angle(tr, k);  // changed again before it settled
          events_[k].back().captured = true;
        }
        events_[k].push_back({s.input.command_rad[k], false, boot_s + s.input.t_s + config_.estimator.schedule.settle_s});
        last_command_[k] = s.input.command_rad[k];
      }
      item.event[k] = events_[k].size() - 1;
    }
    item.truth = tr;
    item.true_motion_input = true_motion_input(s.input, boot_s);
    pending_.push_back(item);
  }

  const sim::ChipSampleTruth* nearest_chip_sample(std::size_t sensor, double abs_t_s) const {
    const sim::ChipSampleTruth* best = nullptr;
    for (const sim::ChipSampleTruth& c : chip_samples_[sensor])
      if (best == nullptr || std::abs(c.t_s - abs_t_s) < std::abs(best->t_s - abs_t_s)) best = &c;
    return best;
  }

  // The stream sample as the true-motion oracle gets it: each sensor's reading less what its chip
  // made of the true input (C times the chip's ideal output, and the g-sensitivity of the true
  // force), plus what it would have made of the true input at sensor 1's true instant without
  // the airframe vibration. What is left in it is the chips' own errors: noise, bias, quantization.
  std::optional<est::DualImuSample> true_motion_input(const est::DualImuSample& in, double boot_s) {
    const double abs_t1 = boot_s + in.t_s;
    std::array<const sim::ChipSampleTruth*, 2> chip{nearest_chip_sample(0, abs_t1),
                                                    nearest_chip_sample(1, abs_t1 + in.sensor2_offset_s)};
    const sim::TruthSample* at1 = chip[0] != nullptr ? truths_.nearest(chip[0]->t_s) : nullptr;
    const bool found = chip[1] != nullptr && at1 != nullptr && std::abs(at1->t_s - chip[0]->t_s) < kSameInstantS &&
                       std::abs(chip[0]->t_s - abs_t1) < kChipMatchS &&
                       std::abs(chip[1]->t_s - abs_t1 - in.sensor2_offset_s) < kChipMatchS;
    if (!found) {
      ++result_.true_motion_unmatched;
      return std::nullopt;
    }
    result_.max_chip_offset_s = std::max({result_.max_chip_offset_s, std::abs(chip[0]->t_s - abs_t1),
                                          std::abs(chip[1]->t_s - abs_t1 - in.sensor2_offset_s)});
    est::DualImuSample out = in;
    out.t_s = chip[0]->t_s - boot_s;
    out.sensor2_offset_s = 0.0;
    for (std::size_t k = 0; k < 2; ++k) {
      const sim::SensorCalibrationTruth& t = unit_.sensor[k];
      const Eigen::Vector3d force_change = scored_force(*at1, k) - chip[k]->accel_mps2;
      out.gyro_radps[k] += t.gyro_scale_misalignment * (scored_rate(*at1, k) - chip[k]->gyro_radps) + t.g_sensitivity * force_change;
      out.accel_mps2[k] += t.accel_scale_misalignment * force_change;
    }
    return out;
  }

  void drain_oracle(bool flush) {
    while (!pending_.empty()) {
      OracleItem& item = pending_.front();
      for (std::size_t k = 0; k < 2; ++k) {
        CommandEvent& e = events_[k][item.event[k]];
        if (!e.captured && !flush) return;
        if (!e.captured) {
          e.theta = oracle_angle(truths_.latest() != nullptr ? *truths_.latest() : item.truth, k);
          e.captured = true;
        }
        item.input.command_rad[k] = e.theta;
      }
      const est::EstimatorOutput& o = oracle_.step(item.input);
      const sim::TruthSample& tr = item.truth;
      score(Method::oracle, item.input.t_s, o.gyro_radps, o.accel_mps2, scored_rate(tr), scored_force(tr));
      if (item.true_motion_input) {
        item.true_motion_input->command_rad = item.input.command_rad;
        const est::EstimatorOutput& l = true_motion_oracle_.step(*item.true_motion_input);
        score(Method::oracle_true_motion, item.input.t_s, l.gyro_radps, l.accel_mps2, scored_rate(tr), scored_force(tr));
      }
      if (o.settled[0] && o.settled[1]) {
        // What its filter should hold is de-rotated with the angles the servos really rest at: an
        // oracle that estimates the landings holds each landing error apart from the biases.
        const std::array<double, 2> at = estimate_landings_ ? std::array<double, 2>{tr.theta_rad[0], tr.theta_rad[1]}
                                                            : std::array<double, 2>{item.input.command_rad[0], item.input.command_rad[1]};
        const simboard::FilterBias b = simboard::filter_bias(oracle_config_, unit_, at, tr);
        score_bias(1, item.input.t_s, oracle_, b.gyro.data(), b.accel.data());
      }
      pending_.pop_front();
    }
  }

  struct Calibration {
    Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero(), accel_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero(), accel = Eigen::Vector3d::Zero();
    double count = 0.0, start_s = 0.0;
    bool done = false;
  };

  // The angle the oracle de-rotates servo k with: where it landed, or with --oracle-fitted landings
  // where it lands on average for its command.
  double oracle_angle(const sim::TruthSample& t, std::size_t k) const {
    return estimate_landings_ ? t.theta_mean_landing_rad[k] : t.theta_rad[k];
  }

  const RunSpec& spec_;
  const fw::UnitConfig& config_;
  const sim::UnitCalibrationTruth& unit_;
  RunResult& result_;
  const fw::Superloop* loop_ = nullptr;
  est::EstimatorConfig oracle_config_;
  est::Estimator<double> oracle_;
  est::Estimator<double> true_motion_oracle_;
  bool estimate_landings_;
  static constexpr std::size_t kChipSamplesKept = 64;
  static constexpr double kChipMatchS = 1e-3;     // the stream's instants are exact to µs; a period is 5 ms
  static constexpr double kSameInstantS = 1e-7;   // truth is recorded at sensor 1's sample instants
  std::array<std::deque<sim::ChipSampleTruth>, 2> chip_samples_;
  bool step_flag_on_ = false;
  est::Geometry baseline_geometry_;
  simboard::FilterBiasTruth filter_bias_truth_;  // what the firmware's filters should hold
  TruthHistory truths_;
  std::array<std::vector<CommandEvent>, 2> events_;
  std::array<double, 2> last_command_{};
  std::deque<OracleItem> pending_;
  std::array<Calibration, 2> calibration_;
  std::array<std::uint64_t, 2> nees_tick_{};
};

}  // namespace

RunResult run_case(const RunSpec& spec) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.spec = spec;
  if (!spec.scenario.unit.faults.empty()) result.fault_at_s = hal::to_seconds(spec.scenario.unit.faults.front().at);
  fw::UnitConfig config = spec.firmware;
  if (spec.calibration) est::apply_calibration(*spec.calibration, config.estimator);
  sim::SimUnitConfig unit_config = spec.scenario.unit;
  unit_config.unit_seed = spec.unit_seed;
  simboard::SimBoard sim(unit_config, config, spec.seed);
  const sim::UnitCalibrationTruth unit_truth = sim.unit().calibration_truth();
  Scorer scorer(spec, config, unit_truth, result);
  sim.add_truth_sink([&scorer](const sim::TruthSample& t) { scorer.on_truth(t); });
  sim.unit().set_chip_sample_sink([&scorer](const sim::ChipSampleTruth& c) { scorer.on_chip_sample(c); });
  fw::Superloop loop(sim.board(), config);
  scorer.attach(loop);
  loop.set_observer(&scorer);
  if (!loop.start(result.error)) return result;
  if (spec.single_imu) loop.set_rotation_enabled(false);
  // The fault script's times are sim-clock times; the scores are on the stream's time base.
  if (result.fault_at_s) *result.fault_at_s -= hal::to_seconds(loop.boot_time());
  const std::array<sim::I2cDeviceStats, 3> traffic_start = sim.chip_traffic();
  const std::uint64_t pairs_start = loop.counters().pairs;
  sim.run_until(loop, loop.boot_time() + hal::from_seconds(spec.duration_s));
  scorer.finish();

  result.pairs = loop.counters().pairs;
  result.pairing_drops = loop.pairer().unpaired_drops() + loop.pairer().overflow_drops();
  const double pairs = static_cast<double>(std::max<std::uint64_t>(1, loop.counters().pairs - pairs_start));
  const std::array<sim::I2cDeviceStats, 3> traffic_end = sim.chip_traffic();
  for (std::size_t d = 0; d < 3; ++d) {
    const sim::I2cDeviceStats& now = traffic_end[d];
    const sim::I2cDeviceStats& then = traffic_start[d];
    result.i2c_bytes_per_sample[d] =
        static_cast<double>(now.bytes_read + now.bytes_written - then.bytes_read - then.bytes_written) / pairs;
    result.i2c_transactions_per_sample[d] = static_cast<double>(now.transactions - then.transactions) / pairs;
  }
  const auto& g = loop.estimator().gyro_filter();
  const auto& a = loop.estimator().accel_filter();
  result.gyro_filter_counts = {g.accepted_updates(), g.rejected_updates(), g.recoveries()};
  result.accel_filter_counts = {a.accepted_updates(), a.rejected_updates(), a.recoveries()};
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace driftless::bench

#include "procedure_simulator.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "driftless/estimator/geometry.hpp"
#include "driftless/estimator/schedule.hpp"
#include "driftless/sim_hal/random.hpp"

namespace driftless::cal::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEarthRate = 7.292115e-5;

// Independent of the fit's tables: the six attitudes written out, C_NB = Rz·Ry·Rx.
Eigen::Matrix3d attitude(int orientation) {
  static const double angles[6][2] = {{0, 0}, {180, 0}, {0, -90}, {0, 90}, {90, 0}, {-90, 0}};  // roll, pitch
  const auto& a = angles[orientation];
  return (Eigen::AngleAxisd(a[1] * kDeg, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(a[0] * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double gravity(double latitude_rad) {
  const double s2 = std::sin(latitude_rad) * std::sin(latitude_rad);
  return 9.7803253359 * (1.0 + 0.00193185265241 * s2) / std::sqrt(1.0 - 0.00669437999013 * s2);
}

Eigen::Matrix3d random_scale(sim::Rng& rng, double scale, double cross) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) += r == c ? rng.symmetric(scale) : rng.symmetric(cross);
  return m;
}

Eigen::Vector3d random_vector(sim::Rng& rng, double half_range) {
  return {rng.symmetric(half_range), rng.symmetric(half_range), rng.symmetric(half_range)};
}

Eigen::Vector3d normal_vector(sim::Rng& rng) { return {rng.normal(), rng.normal(), rng.normal()}; }

// The table's motion through one step: angle and rate about the vertical, and the attitude.
struct Motion {
  Eigen::Matrix3d body_to_nav;
  Eigen::Vector3d rate_b;
};

class Timeline {
 public:
  Timeline(const SimulatorOptions& o) : options_(o) {
    double t = o.start_s;
    for (std::size_t k = 0; k < o.steps.size(); ++k) {
      const Step& s = o.steps[k];
      Phase rest{t, t + s.rest_s, static_cast<int>(k), Phase::rest, 0, 0, 0};
      phases_.push_back(rest);
      t = rest.end;
      if (s.swing_rate_dps > 0.0) {
        const double rate = s.swing_rate_dps * kDeg;
        const double targets[5] = {90, -90, 90, -90, 0};
        double from = 0.0;
        for (double target_deg : targets) {
          const double to = target_deg * kDeg;
          const double duration = std::abs(to - from) / rate + o.turnaround_s;
          phases_.push_back({t, t + duration, static_cast<int>(k), Phase::swing, from, to, rate});
          t += duration;
          from = to;
        }
      }
      if (k + 1 < o.steps.size()) {
        phases_.push_back({t, t + o.reorient_s, static_cast<int>(k), Phase::reorient, 0, 0, 0});
        t += o.reorient_s;
      }
    }
    end_ = t;
  }
  double end() const { return end_; }

  // Table angle about the vertical and the body's attitude and rate at t.
  Motion at(double t, double latitude_rad) const {
    const Phase* p = &phases_.back();
    for (const Phase& q : phases_) {
      if (t < q.end) {
        p = &q;
        break;
      }
    }
    const Eigen::Matrix3d start = attitude(options_.steps[static_cast<std::size_t>(p->step)].orientation);
    double psi = 0.0, psi_rate = 0.0;
    Eigen::Matrix3d c = start;
    Eigen::Vector3d reorient_rate_b = Eigen::Vector3d::Zero();
    if (p->kind == Phase::swing) {
      // Rate ramps with a raised cosine over turnaround_s at both ends of the leg.
      const double ramp = options_.turnaround_s;
      const double sign = p->to > p->from ? 1.0 : -1.0;
      const double u = t - p->start;
      const double length = p->end - p->start;
      const double plateau = length - ramp;  // rate·plateau = distance
      const auto ramp_up = [&](double x) { return 0.5 * (x - ramp / kPi * std::sin(kPi * x / ramp)); };
      double distance;
      if (u < ramp) {
        psi_rate = p->rate * 0.5 * (1.0 - std::cos(kPi * u / ramp));
        distance = p->rate * ramp_up(u);
      } else if (u < plateau) {
        psi_rate = p->rate;
        distance = p->rate * (ramp_up(ramp) + (u - ramp));
      } else {
        const double v = length - u;
        psi_rate = p->rate * 0.5 * (1.0 - std::cos(kPi * v / ramp));
        distance = std::abs(p->to - p->from) - p->rate * ramp_up(v);
      }
      psi = p->from + sign * distance;
      psi_rate *= sign;
      c = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix() * start;
    } else if (p->kind == Phase::reorient) {
      const Eigen::Matrix3d next = attitude(options_.steps[static_cast<std::size_t>(p->step) + 1].orientation);
      const Eigen::AngleAxisd delta(start.transpose() * next);  // in B
      const double u = (t - p->start) / (p->end - p->start);
      const double s = u * u * (3.0 - 2.0 * u);
      const double ds = 6.0 * u * (1.0 - u) / (p->end - p->start);
      c = start * Eigen::AngleAxisd(s * delta.angle(), delta.axis()).toRotationMatrix();
      reorient_rate_b = ds * delta.angle() * delta.axis();
    }
    const Eigen::Vector3d earth_n(0.0, kEarthRate * std::cos(latitude_rad), kEarthRate * std::sin(latitude_rad));
    Motion m;
    m.body_to_nav = c;
    m.rate_b = c.transpose() * (earth_n + psi_rate * Eigen::Vector3d::UnitZ()) + reorient_rate_b;
    return m;
  }

 private:
  struct Phase {
    double start, end;
    int step;
    enum Kind { rest, swing, reorient } kind;
    double from, to, rate;
  };
  SimulatorOptions options_;
  std::vector<Phase> phases_;
  double end_ = 0.0;
};

}  // namespace

GaugeTruth in_symmetric_gauge(const TrueSensor& truth) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(truth.accel_scale * truth.accel_scale.transpose());
  const Eigen::Matrix3d p = eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::Matrix3d q = p.inverse() * truth.accel_scale;  // C_a = P·Q
  GaugeTruth g;
  g.accel_scale = p;
  g.gyro_scale = truth.gyro_scale * q.transpose();
  g.g_sensitivity = truth.g_sensitivity * q.transpose();
  for (std::size_t e = 0; e < 2; ++e) g.end_rotation[e] = truth.end_rotation[e] * q.transpose();
  return g;
}

SimulatedProcedure simulate_procedure(const SimulatorOptions& options, const est::EstimatorConfig& config) {
  sim::Rng rng(options.seed, 0x7100);
  std::array<TrueSensor, 2> sensors;
  for (int i = 0; i < 2; ++i) {
    TrueSensor& s = sensors[static_cast<std::size_t>(i)];
    s.accel_scale = random_scale(rng, 0.03, 0.02);
    s.gyro_scale = random_scale(rng, 0.03, 0.02);
    s.g_sensitivity = Eigen::Matrix3d::NullaryExpr([&] { return rng.symmetric(0.1 * kDeg / 9.81); });
    for (int e = 0; e < 2; ++e) {
      const double angle = e == 0 ? -kPi / 2 : kPi / 2;
      const Eigen::Matrix3d nominal =
          est::rotation_about<double>(config.geometry.axis[static_cast<std::size_t>(i)], angle) *
          config.geometry.mounting[static_cast<std::size_t>(i)];
      const Eigen::Vector3d error = random_vector(rng, 1.5 * kDeg);
      s.end_rotation[static_cast<std::size_t>(e)] = Eigen::AngleAxisd(error.norm(), error.normalized()).toRotationMatrix() * nominal;
    }
    s.gyro_bias = random_vector(rng, 20.0 * kDeg);
    s.accel_bias = random_vector(rng, 0.5);
  }
  return simulate_procedure(options, config, sensors);
}

SimulatedProcedure simulate_procedure(const SimulatorOptions& options, const est::EstimatorConfig& config,
                                      const std::array<TrueSensor, 2>& sensors) {
  SimulatedProcedure out;
  out.truth = sensors;
  out.recording.source = "simulated procedure";
  const Timeline timeline(options);
  const double latitude = options.latitude_deg * kDeg;
  const double g = gravity(latitude);
  const double dt = 1.0 / config.sample_rate_hz;
  sim::Rng noise(options.seed, 0x7200);
  std::array<Eigen::Vector3d, 2> gyro_bias{sensors[0].gyro_bias, sensors[1].gyro_bias};
  std::array<Eigen::Vector3d, 2> accel_bias{sensors[0].accel_bias, sensors[1].accel_bias};
  const auto samples = static_cast<long>((timeline.end() - options.start_s) / dt);
  std::array<double, 2> previous_command{0.0, 0.0};
  std::array<double, 2> changed_at{options.start_s, options.start_s};
  sim::Rng landings(options.seed, 0x7300);
  std::array<double, 2> landing_rad{0.0, 0.0};
  for (long n = 0; n < samples; ++n) {
    const double t = options.start_s + static_cast<double>(n) * dt;
    const Motion m = timeline.at(t, latitude);
    const Eigen::Vector3d force_b = m.body_to_nav.transpose() * Eigen::Vector3d(0.0, 0.0, g);
    const est::ScheduleState state = est::schedule_at(config.schedule, t - options.start_s);
    run::RawRow row;
    row.t_s = t;
    for (std::size_t i = 0; i < 2; ++i) {
      // The firmware sends its de-rotation angle as a float.
      const double command = static_cast<double>(static_cast<float>(state.command_rad[i]));
      if (n == 0 || command != previous_command[i]) {
        changed_at[i] = t;
        landing_rad[i] = landings.symmetric(options.servo_repeatability_deg * kDeg);
      }
      previous_command[i] = command;
      row.command_rad[i] = command;
      const TrueSensor& s = sensors[i];
      // In transit the sensor is somewhere between the ends; only settled samples are fitted.
      const double since = t - changed_at[i];
      const Eigen::Matrix3d at_end =
          est::rotation_about<double>(config.geometry.axis[i], landing_rad[i]) * s.end_rotation[command >= 0.0 ? 1 : 0];
      const Eigen::Matrix3d to_body =
          since >= config.schedule.transit_s || n == 0
              ? at_end
              : est::rotation_about<double>(config.geometry.axis[i], (since / config.schedule.transit_s - 1.0) * 2.0 * command) * at_end;
      const Eigen::Vector3d omega_s = to_body.transpose() * m.rate_b;
      const Eigen::Vector3d force_s = to_body.transpose() * force_b;
      gyro_bias[i] += config.gyro.bias_random_walk[i] * std::sqrt(dt) * normal_vector(noise);
      accel_bias[i] += config.accel.bias_random_walk[i] * std::sqrt(dt) * normal_vector(noise);
      const Eigen::Vector3d gyro = s.gyro_scale * omega_s + s.g_sensitivity * force_s + gyro_bias[i] +
                                   config.gyro.noise_density[i] / std::sqrt(dt) * normal_vector(noise);
      const Eigen::Vector3d accel =
          s.accel_scale * force_s + accel_bias[i] + config.accel.noise_density[i] / std::sqrt(dt) * normal_vector(noise);
      for (int a = 0; a < 3; ++a) {
        // The stream carries floats.
        row.gyro_radps[i][static_cast<std::size_t>(a)] = static_cast<double>(static_cast<float>(gyro(a)));
        row.accel_mps2[i][static_cast<std::size_t>(a)] = static_cast<double>(static_cast<float>(accel(a)));
      }
      row.temp_c[i] = 25.0;
    }
    out.recording.rows.push_back(row);
  }
  return out;
}

}  // namespace driftless::cal::test
